#include "report/scales.hpp"

#include <algorithm>
#include <cmath>

namespace footing::scales {

std::vector<double> nice(double lo, double hi, int target) {
  // A range that is flat to rounding is widened, so that ticks step through representable values.
  if (!(hi - lo > 1e-9 * std::max({std::abs(lo), std::abs(hi), 1e-300}))) {
    const double mid = 0.5 * (lo + hi), d = std::abs(mid) > 0 ? std::abs(mid) * 0.1 : 1.0;
    lo = mid - d, hi = mid + d;
  }
  const double raw = (hi - lo) / target, mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag, step = (f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10) * mag;
  std::vector<double> t;
  const double first = std::ceil(lo / step - 1e-9);
  for (int i = 0; i <= 4 * target; ++i) {
    const double v = (first + i) * step;
    if (v > hi + step * 1e-9) break;
    t.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
  }
  return t;
}

std::string viridis(double t) {
  static const double stops[5][3] = {
      {68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  const double u4 = std::clamp(std::isnan(t) ? 0.0 : t, 0.0, 1.0) * 4;
  const int i = std::min(3, static_cast<int>(u4));
  const double u = u4 - i;
  const auto channel = [&](int c) {
    return static_cast<int>(std::lround(stops[i][c] + u * (stops[i + 1][c] - stops[i][c])));
  };
  return fmt::format("#{:02x}{:02x}{:02x}", channel(0), channel(1), channel(2));
}

}  // namespace footing::scales
