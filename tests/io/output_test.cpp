// The sweep's and the map's outputs: what their columns need of the analysis. A sweep of a few
// columns, or a map, computes only the parts its cells read; the cells must be the ones a full
// analysis writes.
#include "footing/output.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "footing/scenario.hpp"
#include "support/examples.hpp"

namespace {

using namespace footing;

std::vector<std::string> every_column() {
  std::string header = csv_header();
  header.pop_back();  // the newline
  std::vector<std::string> names;
  std::size_t start = 0;
  for (std::size_t comma; (comma = header.find(',', start)) != std::string::npos; start = comma + 1)
    names.push_back(header.substr(start, comma - start));
  names.push_back(header.substr(start));
  return names;
}

// Calls f(name, model, q) at 21 places of foot A around each example's own q.
template <class F>
void over_examples(const F& f) {
  test::for_each_example(
      [&](const std::filesystem::path& path, const Scenario& sc, const Model& m) {
        for (int i = 0; i <= 20; ++i) f(path.filename().string(), m, sc.q - 0.1 + 0.01 * i);
      });
}

// Each column asked for alone, as CSV and as a .npy record (where +inf and NaN differ), is the
// full analysis's cell. Each column has a value somewhere, so a column left without its part
// cannot pass as always empty.
TEST(SweepColumns, EachColumnAloneIsWrittenAsTheFullAnalysisWritesIt) {
  const std::vector<std::string> names = every_column();
  ASSERT_EQ(names.size(), 34u);
  std::vector<int> with_value(names.size(), 0);
  int rows = 0;
  over_examples([&](const std::string& example, const Model& m, double q) {
    Workspace ws;
    const Analysis full = analyze(m, ws, q);
    for (std::size_t k = 0; k < names.size(); ++k) {
      const SweepColumns one = parse_sweep_columns(names[k]);
      std::string expected, got;
      append_csv_row(full, expected, one);
      with_value[k] += expected != "\n";
      const Analysis part = analyze(m, ws, q, analysis_for_columns(one));
      append_csv_row(part, got, one);
      append_npy_record(full, expected, one);
      append_npy_record(part, got, one);
      EXPECT_EQ(got, expected) << example << " q = " << q << " column " << names[k];
    }
    // Every column at once, as CSV and as .npy records.
    std::string expected, got;
    append_csv_row(full, expected);
    append_npy_record(full, expected);
    const Analysis all = analyze(m, ws, q, analysis_for_columns({}));
    append_csv_row(all, got);
    append_npy_record(all, got);
    EXPECT_EQ(got, expected) << example << " q = " << q;
    rows += full.pose.status == PoseStatus::ok;
  });
  EXPECT_GT(rows, 250);
  for (std::size_t k = 0; k < names.size(); ++k)
    EXPECT_GT(with_value[k], 0) << names[k] << " is never written";
}

TEST(SweepColumns, OnlyThePartsTheColumnsReadAreComputed) {
  const auto needs = [](const char* names) {
    return analysis_for_columns(parse_sweep_columns(names));
  };
  const auto parts = [](const AnalysisOptions& o) {
    const StaticsParts& p = o.statics.parts;
    return fmt::format("{}{}{}{}{}{}", o.derivatives ? 'D' : '-', p.mu_star ? 'M' : '-',
                       p.lambda_interval ? 'I' : '-', p.support ? 'S' : '-',
                       p.leg_loads ? 'L' : '-', p.critical_tilt ? 'T' : '-');
  };
  // The pose and the vertical solution need no part; each other column its own.
  EXPECT_EQ(parts(needs("q,status,pitch,contact_B_feature,vertical_N_A,vertical_mu_required")),
            "------");
  EXPECT_EQ(parts(needs("mu_star_A")), "-M----");
  EXPECT_EQ(parts(needs("mu_star_f_B")), "-M----");
  EXPECT_EQ(parts(needs("feasible")), "--I---");
  EXPECT_EQ(parts(needs("lambda_hi")), "--I---");
  EXPECT_EQ(parts(needs("margin")), "---S--");
  EXPECT_EQ(parts(needs("support_lo")), "---S--");
  EXPECT_EQ(parts(needs("d2V")), "D-----");
  EXPECT_EQ(parts(needs("tilt_up")), "-----T");
  EXPECT_EQ(parts(needs("q,dV,mu_star_B,lambda_lo")), "DMI---");
  // Every column: everything but the leg loads, which no column holds.
  EXPECT_EQ(parts(analysis_for_columns({})), "DMIS-T");
}

// A map point, and the μ* a heat map or the viewer's friction plot reads, from their reduced
// analyses: the full analysis's, as CSV and as .npy records.
TEST(MapPoint, TheMapsAnalysisGivesTheFullAnalysisPoint) {
  int points = 0;
  over_examples([&](const std::string& example, const Model& m, double q) {
    Workspace ws;
    const Analysis full = analyze(m, ws, q);
    const MapPoint f = map_point(0.5, full),
                   p = map_point(0.5, analyze(m, ws, q, analysis_for_map()));
    std::string expected, got;
    append_map_csv_row(f, expected);
    append_map_npy_record(f, expected);
    append_map_csv_row(p, got);
    append_map_npy_record(p, got);
    EXPECT_EQ(got, expected) << example << " q = " << q;
    const auto [mu_full, required_full] = friction_needed_json(full);
    const auto [mu, required] = friction_needed_json(analyze(m, ws, q, analysis_for_mu_star()));
    EXPECT_EQ(mu, mu_full) << example << " q = " << q;
    EXPECT_EQ(required, required_full) << example << " q = " << q;
    points += !std::isnan(f.mu_star);
  });
  EXPECT_GT(points, 250);
}

}  // namespace

namespace {

// No output shows a negative zero: on the step (foot A on the tread, tip B against the face) the
// tread's normal is (−0, 1) and the statics hold zeros computed as −0 and as −1e-17.
TEST(Output, NoNegativeZeroInTextOrJson) {
  int poses = 0;
  test::for_each_example(
      [&](const std::filesystem::path& path, const Scenario& sc, const Model& m) {
        Workspace ws;
        for (int i = -10; i <= 10; ++i) {
          const Analysis a = analyze(m, ws, sc.q + 0.0098 * i);
          const std::string json = to_json(m, a).dump(), text = to_table(m, a);
          EXPECT_EQ(json.find("-0.0,"), std::string::npos) << path << " " << json;
          EXPECT_EQ(json.find("-0.0]"), std::string::npos) << path << " " << json;
          EXPECT_EQ(json.find("-0.0}"), std::string::npos) << path << " " << json;
          for (const char* zero : {"-0.000000,", "-0.000000)", "-0.000000 ", "-0.000000°", "-0 N"})
            EXPECT_EQ(text.find(zero), std::string::npos) << path << " " << zero << "\n" << text;
          ++poses;
        }
      });
  EXPECT_GT(poses, 100);
}

}  // namespace
