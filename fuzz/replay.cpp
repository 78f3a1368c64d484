// Replays every committed corpus file through the fuzz targets' entry points, in the normal
// build: an input that once crashed a harness, added to fuzz/corpus/, stays a regression test.
//
//   fuzz_replay CORPUS_DIR   (holding one folder per harness: scenario, polyline_csv, values)
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "entries.hpp"

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  if (argc != 2) {
    fmt::print(stderr, "usage: fuzz_replay CORPUS_DIR\n");
    return 2;
  }
  const std::pair<const char*, void (*)(std::string_view)> harnesses[] = {
      {"scenario", footing::fuzz::scenario},
      {"polyline_csv", footing::fuzz::polyline_csv},
      {"values", footing::fuzz::values}};
  int failed = 0;
  for (const auto& [name, entry] : harnesses) {
    const fs::path dir = fs::path(argv[1]) / name;
    std::vector<fs::path> files;
    if (fs::is_directory(dir))
      for (const auto& e : fs::directory_iterator(dir))
        if (e.is_regular_file()) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    if (files.empty()) {
      fmt::print(stderr, "{}: no corpus files\n", dir.string());
      failed = 1;
    }
    for (const fs::path& f : files) {
      std::ifstream in(f, std::ios::binary);
      const std::string input(std::istreambuf_iterator<char>(in), {});
      entry(input);
    }
    fmt::print("{}: {} files replayed\n", name, files.size());
  }
  return failed;
}
