// Marching squares: the contour of a gridded field at one level.
#include <cmath>

#include "footing/paper_figures.hpp"

namespace footing {

std::vector<ContourSegment> contour(const std::vector<double>& x, const std::vector<double>& y,
                                    const std::vector<std::vector<double>>& v, double level) {
  std::vector<ContourSegment> out;
  for (std::size_t i = 0; i + 1 < y.size() && i + 1 < v.size(); ++i)
    for (std::size_t j = 0; j + 1 < x.size(); ++j) {
      if (v[i].size() < x.size() || v[i + 1].size() < x.size()) continue;
      // Corners counter-clockwise from (x_j, y_i); edge k joins corner k to corner k + 1.
      const double cx[4] = {x[j], x[j + 1], x[j + 1], x[j]};
      const double cy[4] = {y[i], y[i], y[i + 1], y[i + 1]};
      const double cv[4] = {v[i][j], v[i][j + 1], v[i + 1][j + 1], v[i + 1][j]};
      bool finite = true;
      for (double c : cv) finite = finite && std::isfinite(c);
      if (!finite) continue;
      bool above[4];
      for (int k = 0; k < 4; ++k) above[k] = cv[k] > level;
      double px[4], py[4];
      int crossings[4], n = 0;
      for (int k = 0; k < 4; ++k) {
        const int l = (k + 1) % 4;
        if (above[k] == above[l]) continue;
        const double t = (level - cv[k]) / (cv[l] - cv[k]);
        px[k] = cx[k] + t * (cx[l] - cx[k]);
        py[k] = cy[k] + t * (cy[l] - cy[k]);
        crossings[n++] = k;
      }
      const auto segment = [&](int a, int b) { out.push_back({px[a], py[a], px[b], py[b]}); };
      if (n == 2) {
        segment(crossings[0], crossings[1]);
      } else if (n == 4) {
        // A saddle: corners 0 and 2 on one side. Where the centre is on their side too, they are
        // joined through it and the contour cuts off corners 1 and 3; else it cuts off 0 and 2.
        const bool centre_above = (cv[0] + cv[1] + cv[2] + cv[3]) / 4 > level;
        if (centre_above == above[0]) {
          segment(0, 1);  // around corner 1
          segment(2, 3);  // around corner 3
        } else {
          segment(3, 0);  // around corner 0
          segment(1, 2);  // around corner 2
        }
      }
    }
  return out;
}

}  // namespace footing
