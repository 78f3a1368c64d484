// The report: one self-contained HTML page (inline SVG and CSS, opens offline) with, per case,
// its free-body diagram, its values, the seed's answer beside the correct one, and the sweep
// plots over one terrain period; a summary table of all cases at the top.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "footing/scenario.hpp"

namespace footing {

struct ReportCase {
  std::string name;  ///< anchor and heading
  Scenario scenario;
};

/// The seed cases built into the binary (examples/).
std::vector<ReportCase> builtin_report_cases();

/// The page. `progress(done, total)` is called after each case.
std::string report_html(const std::vector<ReportCase>& cases,
                        const std::function<void(long, long)>& progress = {});

/// The q range of one terrain period around q (the domain for a polyline), for sweep plots.
std::pair<double, double> period_window(const Model& model, double q);

}  // namespace footing
