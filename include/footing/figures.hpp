// Figures as self-contained SVG text: the free-body diagram of a pose, and line plots.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "footing/analysis.hpp"
#include "footing/dynamics.hpp"
#include "footing/stand.hpp"

namespace footing {

/// The free-body diagram: terrain, robot (spine, legs, hips, feet), CoM and weight, contact
/// normals, friction cones at the configured μ, the vertical and μ* force solutions as arrows
/// with their values, the λ interval, a legend, a length scale and a force scale.
std::string free_body_diagram_svg(const Model& model, const Analysis& analysis, int width_px = 820);

/// The robot moving along the terrain through a simulation's samples: an animated SVG (SMIL,
/// plays offline in any browser), looping, in real time (at least 2 s a loop).
std::string motion_animation_svg(const Model& model, const Simulation& simulation,
                                 int width_px = 820);

/// One curve of a line plot; NaN values leave gaps.
struct Series {
  std::string label;
  std::vector<double> y;
  std::string colour;
  bool dashed = false;
};

/// A span of x shaded behind the curves (e.g. an interval of q where the robot holds).
struct Band {
  double from = 0, to = 0;
};

/// A line plot with axes, nice ticks, labels with units and a legend.
struct Plot {
  std::string title, x_label, y_label;
  std::vector<double> x;
  std::vector<Series> series;
  std::optional<double> marker_x;  ///< a vertical marker (e.g. the current q)
  std::vector<Band> bands = {};    ///< shaded spans of x, clipped to the plot
  std::string bands_label = {};    ///< the bands' legend entry (none when empty)
};
std::string line_plot_svg(const Plot& plot, int width_px = 620, int height_px = 300);

/// The intervals where the robot holds, as bands.
std::vector<Band> holding_bands(const Stand& stand);

/// Friction needed over q: μ* and the vertical solution's requirement at `q` (NaN: none), the
/// configured μ (foot A's) as a line, and the intervals of `stand` where the robot holds shaded.
Plot friction_needed_plot(const Stand& stand, std::vector<double> q, std::vector<double> mu_star,
                          std::vector<double> mu_vertical, std::optional<double> marker_x = {});

/// The figure of `footing stand --out FILE.svg`: friction_needed_plot over the stand's range, μ*
/// and the vertical solution from `points` evenly spaced analyses.
std::string stand_plot_svg(const Model& model, const Stand& stand, int points = 401,
                           int width_px = 620, int height_px = 300);

/// A heat map of values on a grid (NaN: no value), with a colour bar and, where a level is
/// given, its contour (marked on the colour bar too).
struct HeatMap {
  std::string title, x_label, y_label, value_label;
  std::vector<double> x, y;            ///< grid coordinates (columns, rows)
  std::vector<std::vector<double>> v;  ///< v[row][column]
  std::optional<double> contour_level;
  std::string contour_label;  ///< the contour's legend text ("μ* = 0.6")
};
std::string heat_map_svg(const HeatMap& map, int width_px = 620, int height_px = 360);

}  // namespace footing
