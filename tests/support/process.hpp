// Runs a shell command for a test and returns what it printed on stdout (and on stderr).
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace footing::test {

/// stdout of `cmd`; its exit code in *code when given (-1 when it did not exit normally).
inline std::string capture(const std::string& cmd, int* code = nullptr) {
  std::string out;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return out;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int status = ::pclose(p);
  if (code) *code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

/// What a shell command did: its exit code (-1 when it did not exit normally), stdout, stderr.
struct Outcome {
  int code = -1;
  std::string out, err;
};

/// Runs `cmd` (a sh command line) with stdout and stderr captured, stderr through a file.
inline Outcome run_shell(const std::string& cmd) {
  const std::filesystem::path err_file = std::filesystem::temp_directory_path() /
                                         ("footing_test_stderr_" + std::to_string(::getpid()));
  Outcome r;
  r.out = capture("(" + cmd + ") 2>" + err_file.string(), &r.code);
  std::ifstream e(err_file);
  r.err.assign(std::istreambuf_iterator<char>(e), {});
  std::filesystem::remove(err_file);
  return r;
}

}  // namespace footing::test
