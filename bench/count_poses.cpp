// Runs the rest pose, the full analysis or a map point's analysis on `rounds` passes over STEPS
// (257 unless given) values of q: the workload whose instructions bench/instructions.sh counts
// under callgrind. Instruction counts do not drift with the machine's speed, as times do.
//   count_poses EXAMPLE.yaml Q_FROM Q_TO ROUNDS rest|full|map [STEPS]
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "footing/analysis.hpp"
#include "footing/output.hpp"
#include "footing/scenario.hpp"

int main(int argc, char** argv) {
  if (argc != 6 && argc != 7) {
    std::fprintf(stderr, "usage: count_poses EXAMPLE.yaml Q_FROM Q_TO ROUNDS rest|full|map [STEPS]\n");
    return 2;
  }
  const footing::Model model =
      footing::compile(footing::load_scenario(std::string(FOOTING_SOURCE_DIR) + "/examples/" + argv[1]).model);
  const double from = std::atof(argv[2]), to = std::atof(argv[3]);
  const int rounds = std::atoi(argv[4]);
  const std::string_view stage = argv[5];
  if (stage != "rest" && stage != "full" && stage != "map") {
    std::fprintf(stderr, "count_poses: the stage must be rest, full or map, not %s\n", argv[5]);
    return 2;
  }
  const bool rest = stage == "rest";
  const footing::AnalysisOptions needs = stage == "map" ? footing::analysis_for_map() : footing::AnalysisOptions{};
  const int steps = argc == 7 ? std::atoi(argv[6]) : 257;  // as analysis_bench
  if (steps < 2) {
    std::fprintf(stderr, "count_poses: STEPS must be at least 2, not %s\n", argv[6]);
    return 2;
  }
  footing::Workspace ws;
  double sum = 0;
  for (int r = 0; r < rounds; ++r)
    for (int i = 0; i < steps; ++i) {
      const double q = from + (to - from) * i / (steps - 1);
      sum += rest ? footing::rest_pose(model, ws, q).pitch : footing::analyze(model, ws, q, needs).pose.pitch;
    }
  std::printf("%.17g\n", sum);
  return 0;
}
