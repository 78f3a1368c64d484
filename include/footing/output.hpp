// What users read: the JSON documents and text tables of the analysis results.
#pragma once

#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "footing/analysis.hpp"
#include "footing/dynamics.hpp"
#include "footing/stand.hpp"

namespace footing {

/// The pose document of `footing pose --format json` (docs/cli.md): q, status, message, pose,
/// contacts, body_contact, seed_case.
nlohmann::ordered_json to_json(const Pose& pose);

/// The same as a table a person reads in a terminal.
std::string to_table(const Model& model, const Pose& pose);

/// What a friction plot needs of an analysis, as its JSON document has them: statics.mu_star and
/// statics.vertical.mu_required (both null where there is no statics).
std::pair<nlohmann::ordered_json, nlohmann::ordered_json> friction_needed_json(
    const Analysis& analysis);

/// The document of `footing pose --format json`: the pose document plus "statics" (docs/model.md §8
/// conventions: null for what does not exist, null ends for open intervals, pairs per foot).
nlohmann::ordered_json to_json(const Model& model, const Analysis& analysis);
/// The pose table followed by the statics table.
std::string to_table(const Model& model, const Analysis& analysis);

/// The document of `footing simulate --format json`: status, message, samples, events.
nlohmann::ordered_json to_json(const Simulation& simulation);
/// Its samples as CSV (t, q, v, N_A, N_B, energy, stuck), header first.
std::string to_csv(const Simulation& simulation);

/// A selection of the sweep's columns, in the order asked for (empty: every column).
struct SweepColumns {
  std::vector<int> index;
};
/// Parses comma-separated column names; throws std::invalid_argument naming an unknown column
/// and the columns there are.
SweepColumns parse_sweep_columns(const std::string& names);

/// What the analysis must compute for these columns (empty: every column): the parts no chosen
/// column reads are left out, so a sweep of a few columns costs less. The chosen cells are the
/// same as a full analysis's.
AnalysisOptions analysis_for_columns(const SweepColumns& columns);

/// What a sweep cell holds: a number (a double), a word (one of a few, held as a small code) or a
/// flag (true or false).
enum class CellKind : unsigned char { number, word, flag };
struct SweepColumnInfo {
  std::string_view name;
  CellKind kind;
};
/// The sweep's columns, 0 ≤ column < sweep_column_count(), in the order of the full row.
int sweep_column_count();
SweepColumnInfo sweep_column(int column);
/// A word column's text of a code ("" for −1, a missing cell): status → ok, no_pose;
/// contact_B_feature → A_tip, B_tip, B_leg, A_leg, spine; seed_case → "", same_face, ...
std::string_view sweep_word(int column, int code);

struct SweepLayout;
struct SweepBlock;
/// One analysis's cells of `layout` (sweep.hpp): its numbers and codes into the given rows.
void fill_sweep_row(const Analysis& analysis, const SweepLayout& layout, double* numbers,
                    std::int8_t* codes);
/// A sweep block's rows as CSV lines, .npy records (as below), or JSON documents (the block's
/// analyses, each as `footing pose --format json` writes it, after ",\n" but for row 0).
void append_csv_rows(const SweepBlock& block, std::string& out);
void append_npy_records(const SweepBlock& block, std::string& out);
void append_json_rows(const Model& model, const SweepBlock& block, std::string& out);

/// Sweep rows as CSV: the header line, and one line per analysis appended to `out`. Numbers are
/// written to round-trip exactly; a missing value is an empty cell.
std::string csv_header(const SweepColumns& columns = {});
void append_csv_row(const Analysis& analysis, std::string& out, const SweepColumns& columns = {});

/// Sweep rows as a NumPy .npy file (format 1.0): a header describing a structured array of
/// `rows` records, then one record per analysis appended to `out`. The fields are the CSV's
/// columns: numbers as native doubles (where the CSV cell is empty, NaN, or +inf for a margin
/// without bound), words as byte strings, flags as booleans (false where the CSV cell is empty).
/// The records hold the same doubles the CSV's text reads back to.
std::string npy_header(const SweepColumns& columns, long rows);
/// The .npy (format 1.0) header of a structured array of `rows` records with the fields
/// ('name', 'type') given, e.g. ("q", "<f8"), ("jump", "|b1").
std::string npy_structured_header(const std::vector<std::pair<std::string, std::string>>& fields,
                                  long rows);
void append_npy_record(const Analysis& analysis, std::string& out,
                       const SweepColumns& columns = {});

/// One grid point of `footing map`: the varied key's value, q, the pose's status, μ* (as the
/// factor on the configured μ), feasibility at the configured μ, the margin of x_G, the
/// vertical solution's friction requirement, what the second contact touches and whether the
/// body touches the terrain. NaN where a value does not exist (no pose, no μ*, an empty support
/// interval); the margin is +inf where the support interval has no finite end.
struct MapPoint {
  double value = 0, q = 0;
  PoseStatus status = PoseStatus::no_pose;
  double mu_star = std::numeric_limits<double>::quiet_NaN(), margin = mu_star,
         vertical_mu_required = mu_star;
  bool feasible = false;
  std::optional<Feature> contact_B_feature;  ///< null with no pose
  bool body_contact = false;                 ///< false with no pose
};
MapPoint map_point(double value, const Analysis& analysis);
/// What map_point reads: the analysis without pose derivatives, leg loads and critical tilt.
AnalysisOptions analysis_for_map();
/// What friction_needed_json and a heat map of μ* read: μ* and the vertical solution alone.
AnalysisOptions analysis_for_mu_star();
/// Map rows as CSV (header: the key, q, status, mu_star, feasible, margin, vertical_mu_required,
/// contact_B_feature, body_contact; an empty cell where a value is not finite or there is no
/// contact), as JSON objects (null for those), and as .npy records (the CSV's columns, numbers
/// as doubles, status and contact_B_feature as bytes, feasible and body_contact as booleans).
std::string map_csv_header(const std::string& key);
void append_map_csv_row(const MapPoint& point, std::string& out);
nlohmann::ordered_json to_json(const MapPoint& point);
std::string map_npy_header(const std::string& key, long rows);
void append_map_npy_record(const MapPoint& point, std::string& out);

/// The document of `footing stand --format json` (docs/cli.md) but its "scenario",
/// "scenario_path" and "set": q
/// (from, to), seeds, mu (a pair per foot), the intervals (from, to, holds, reason, no_pose_reason,
/// features, body_contact, mu_star_min, mu_star_max, margin_min, margin_unbounded) and the analyses
/// computed.
nlohmann::ordered_json to_json(const Stand& stand);
/// The intervals as CSV, one row each, header first; as a table a person reads.
std::string to_csv(const Stand& stand);
std::string to_table(const Stand& stand);

/// One line naming the terrain and its parameters ("slope θ = 20°").
std::string describe(const Terrain& terrain);

}  // namespace footing
