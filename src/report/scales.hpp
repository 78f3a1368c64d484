// Axis ticks and the colour ramp shared by the report's plots and the paper figures.
#pragma once

#include <fmt/format.h>

#include <cmath>
#include <string>
#include <vector>

namespace footing::scales {

/// Tick positions at 1, 2 or 5 × 10^k covering [lo, hi], about `target` of them.
std::vector<double> nice(double lo, double hi, int target = 6);

/// A tick's text: the shortest form of the value rounded to 1e-9.
inline std::string label(double v) { return fmt::format("{:g}", std::round(v * 1e9) / 1e9); }

/// The viridis-like ramp through five stops at t in [0, 1] (clamped), as #rrggbb.
std::string viridis(double t);

}  // namespace footing::scales
