// Figures for a paper from the command line's outputs: a sweep, a map, a stand report or a leg
// plan read back from its file and drawn for a journal column, as SVG or PDF from one drawing.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "footing/model.hpp"

namespace footing {

/// A sweep as `footing sweep` writes it (CSV or .npy): per row q (m), μ* of each foot, the
/// vertical solution's friction requirement, whether the pose holds at the configured μ and
/// whether there is a pose. NaN where the file has no value; columns the file lacks are empty.
struct SweepFigureData {
  std::vector<double> q, mu_star_A, mu_star_B, vertical_mu_required;
  std::vector<signed char> feasible, posed;  ///< 1, 0, or −1 where the file does not say
};

/// One interval of a stand report (`footing stand`): q from `from` to `to` (m), whether the robot
/// holds there and why not, and μ*'s extremes over it (NaN where null). Not a StandInterval: the
/// reason is the file's own text, drawn as given whatever its words, and a file need carry only
/// from, to and holds (no features, body contact, no-pose reason or margin).
struct StandBand {
  double from = 0, to = 0;
  bool holds = false;
  std::string reason;  ///< empty where holds or where the report gives none
  double mu_star_min = 0, mu_star_max = 0;
};
struct StandFigureData {
  std::vector<StandBand> intervals;
  std::optional<double> mu;  ///< the configured μ, where the report gives one
  /// The scenario the report was made from ("scenario": its file as `footing stand` was given
  /// it, or "built-in default") and its --set overrides ("set", in order; none in a report that
  /// has no "set"). No scenario where the report records none.
  std::optional<std::string> scenario;
  std::vector<std::string> set;
};

/// A leg plan (`footing plan`, JSON or CSV): per q (m) the legs L1, L2 (m), the objective's value,
/// and whether q lies on a plateau or where the plan jumps.
struct PlanFigureData {
  std::string objective;  ///< the objective's name ("" where the file does not say)
  std::vector<double> q, L1, L2, value;
  std::vector<bool> plateau, jump;
};

/// A map (`footing map`, CSV or .npy): μ* on the grid of q (columns) and the varied key's values
/// (rows), v[row][column], NaN where there is none.
struct MapFigureData {
  std::string key;
  std::vector<double> q, values;
  std::vector<std::vector<double>> mu_star;
};

using FigureData = std::variant<SweepFigureData, StandFigureData, PlanFigureData, MapFigureData>;

/// Reads an output file, telling its kind from its extension (.csv, .npy, .json) and its columns
/// or keys; extra columns and keys are ignored. Throws InputError naming the file and what is
/// missing: an unknown kind, a missing column, a malformed row, no rows.
FigureData read_figure_data(const std::filesystem::path& file);
/// The same from the file's bytes; `name` names it in messages and gives the extension.
FigureData read_figure_data(const std::string& bytes, const std::string& name);

/// What a figure needs beyond its file: the column width and, where given, the scenario (its
/// terrain beneath a sweep, its μ as a line and as the map's contour).
struct FigureOptions {
  double width_mm = 89;  ///< a journal column; the height follows from the figure's panels
  std::optional<Model> model;
  std::optional<double> mu;  ///< overrides the model's μ (and a stand report's own)
};

enum class FigureFormat { svg, pdf };

/// Throws InputError (naming `source`) where `model` is not the scenario the stand report was made
/// from: it has the other kind of friction (one coefficient or one per foot), or at the middle of
/// an interval wider than 10⁻⁶ of the report's range it gives another answer (a pose or none; μ*,
/// the factor k with per-foot friction, within the report's μ or 1, or above it). paper_figure
/// holds FigureOptions::model to a stand report so, naming "--scenario".
void check_stand_scenario(const StandFigureData& report, const Model& model,
                          const std::string& source);

/// The scenario a stand report records, rebuilt and held to the report: its file (a relative name
/// from the current directory where that file exists, else from the folder of `report_file`; the
/// built-in default where it records "built-in default") with its overrides applied in order.
/// Nothing where the report records no scenario. Throws InputError naming `report_file` and why
/// where the file is in neither place or cannot be read, an override or value is refused, or
/// check_stand_scenario refuses the result.
std::optional<Model> recorded_stand_model(const StandFigureData& report,
                                          const std::filesystem::path& report_file);

/// The figure as SVG text (sized in mm, text as text) or as a one-page PDF of the same drawing.
std::string paper_figure(const FigureData& data, const FigureOptions& options, FigureFormat format);

/// An axis label for a scenario key: the key and its unit from the scenario reference
/// ("robot.leg_lengths[1] (m)"; the key alone where it has no unit).
std::string key_axis_label(const std::string& key);

/// A straight piece of a contour line, in the grid's coordinates.
struct ContourSegment {
  double x0, y0, x1, y1;
};
/// The contour of v (v[row][column] at (x[column], y[row])) at `level`, by marching squares with
/// linear interpolation along cell edges: exact for a field linear in x and y. Cells with a NaN
/// corner give nothing; a saddle cell is split by its centre's mean value.
std::vector<ContourSegment> contour(const std::vector<double>& x, const std::vector<double>& y,
                                    const std::vector<std::vector<double>>& v, double level);

}  // namespace footing
