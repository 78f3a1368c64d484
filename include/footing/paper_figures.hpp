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
  /// The scenario the report was made from: "scenario", its file as `footing stand` was given it
  /// (none where the report records none); "scenario_path", that file's absolute path (none where
  /// the report has no such key or it is null); whether it is the built-in default
  /// ("scenario_path" null, or in a report without "scenario_path" "scenario" "built-in
  /// default"); and its --set overrides ("set", in order; none where it is missing or null).
  std::optional<std::string> scenario;
  /// Its seeds, "q" {"from", "to"} and "seeds": the q the report's search started from
  /// (stand_seed; none in a report written by hand).
  struct Seeds {
    double from = 0, to = 0;
    long count = 0;
  };
  std::optional<Seeds> seeds;
  std::optional<std::filesystem::path> scenario_path;
  bool builtin_default = false;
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

/// A scenario's μ* over a stand report's range: per q (m) the factor k (μ* itself where the
/// friction is one coefficient), NaN where there is none (the curve is broken there).
struct StandCurve {
  std::vector<double> q, k;
};

/// What a figure needs beyond its file: the column width and, where given, the scenario (its
/// terrain beneath a sweep, its μ as a line and as the map's contour, μ* over a stand report).
struct FigureOptions {
  double width_mm = 89;  ///< a journal column; the height follows from the figure's panels
  std::optional<Model> model;
  std::optional<double> mu;  ///< overrides the model's μ (and a stand report's own)
  /// A stand report's μ* from `model` as stand_curve gave it, drawn as it is (a model held to the
  /// report once: recorded_stand_scenario gives both). Without it paper_figure samples `model`
  /// over the report itself, holding it to the report as stand_curve does, naming "--scenario".
  std::optional<StandCurve> stand_curve;
};

enum class FigureFormat { svg, pdf };

/// μ* of `model` over the stand report's intervals, each sampled on its own with its ends (about
/// 801 points over the whole range, at least three an interval; an interval without a pose is
/// one NaN in the curve), once `model` is held to the report. Throws InputError (naming `source`)
/// where `model` is not the scenario the report was made from: it has the other kind of friction
/// (one coefficient or one per foot), or at one of the report's seeds (stand_seed) it gives
/// another answer than the seed's interval (a pose or none; μ*, the factor k with per-foot
/// friction, within the report's μ or 1, or above it, or none) or a μ* outside the interval's
/// [mu_star_min, mu_star_max] by more than 10⁻⁶ + 10⁻⁶ |μ*|. A report without seeds is held to
/// its answers at its intervals' middles. Between seeds the curve is drawn, not held to the
/// report, which may have missed what it shows there.
StandCurve stand_curve(const StandFigureData& report, const Model& model,
                       const std::string& source);

/// A stand report's own scenario, rebuilt, and its μ* over the report (stand_curve).
struct StandScenario {
  Model model;
  StandCurve curve;
};

/// The scenario a stand report records, rebuilt and held to the report: its file (where the
/// report's "scenario_path" leads, else its "scenario" name from the current directory, else
/// that name's last part beside `report_file`; none for the built-in default) with the report's
/// overrides applied in order, then `more_sets` after them. Nothing where the report records no
/// scenario. Throws InputError naming `report_file` and why where the report names no file, the
/// file is in none of those places, is not a file or cannot be read, an override or value is
/// refused, or stand_curve refuses the result.
std::optional<StandScenario> recorded_stand_scenario(
    const StandFigureData& report, const std::filesystem::path& report_file,
    const std::vector<std::string>& more_sets = {});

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
