// footing: the command line. A thin edge: parse, load, call the library, print.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cmath>
#include <cstdio>

#include "footing/error.hpp"
#include "footing/pose.hpp"

int main(int argc, char** argv) {
  CLI::App app{"footing: exact statics of a two-legged robot on terrain"};
  app.set_version_flag("--version", FOOTING_VERSION);
  double q = 0.0;
  auto* pose_cmd = app.add_subcommand("pose", "The rest pose at one place of foot A");
  pose_cmd->add_option("--q", q, "x of foot A, m")->required();
  app.require_subcommand(1);
  CLI11_PARSE(app, argc, argv);
  try {
    footing::ModelSpec spec;
    const footing::Model model = footing::compile(spec);
    footing::Workspace ws;
    const footing::Pose p = footing::rest_pose(model, ws, q);
    fmt::print("status {}: {}\n", footing::to_string(p.status), footing::describe(p));
    if (p.status == footing::PoseStatus::ok) {
      fmt::print("pitch {:.12f} rad\n", p.pitch);
      for (const auto& c : p.contacts)
        fmt::print("{:6} ({:.12f}, {:.12f}) n=({:.6f},{:.6f})\n", footing::to_string(c.feature), c.point_W.x(),
                   c.point_W.y(), c.normal_W.x(), c.normal_W.y());
    }
  } catch (const footing::SpecError& e) {
    fmt::print(stderr, "footing: {}\n", e.what());
    return 2;
  }
  return 0;
}
