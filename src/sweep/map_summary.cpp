// A map summed up per value of its key: worst and mean μ*, and the fraction of q that holds.
#include <charconv>
#include <cmath>

#include "footing/sweep.hpp"

namespace footing {

void MapSummary::start(const RunExtent& extent) {
  if (next_) next_->start(extent);
}

void MapSummary::encode(const MapBlock& block, std::string& bytes) const {
  if (next_) next_->encode(block, bytes);
}

void MapSummary::write(const MapBlock& block, const std::string& bytes) {
  for (long j = 0; j < block.rows; ++j) {
    const MapPoint& p = block.points[static_cast<std::size_t>(j)];
    const auto r = static_cast<std::size_t>((block.first + j) / q_count_);
    if (rows_.size() <= r) {
      rows_.resize(r + 1);
      mu_star_sum_.resize(r + 1, 0.0);
      rows_[r].value = p.value;
    }
    MapSummaryRow& row = rows_[r];
    ++row.points;
    if (p.status == PoseStatus::ok) ++row.posed;
    if (p.feasible) ++row.holding;
    if (std::isfinite(p.mu_star)) {
      ++row.with_mu_star;
      mu_star_sum_[r] += p.mu_star;
      row.worst_mu_star =
          std::isnan(row.worst_mu_star) ? p.mu_star : std::max(row.worst_mu_star, p.mu_star);
    }
  }
  if (next_) next_->write(block, bytes);
}

void MapSummary::finish(const RunExtent& extent) {
  if (next_) next_->finish(extent);
}

std::vector<MapSummaryRow> MapSummary::rows() const {
  std::vector<MapSummaryRow> out = rows_;
  for (std::size_t r = 0; r < out.size(); ++r)
    if (out[r].with_mu_star > 0)
      out[r].mean_mu_star = mu_star_sum_[r] / static_cast<double>(out[r].with_mu_star);
  return out;
}

namespace {

void append_shortest(double v, std::string& out) {
  if (!std::isfinite(v)) return;  // no value: an empty cell
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

}  // namespace

std::string map_summary_csv(const std::string& key, const std::vector<MapSummaryRow>& rows) {
  std::string out = key + ",points,posed,worst_mu_star,mean_mu_star,holding_fraction\n";
  for (const MapSummaryRow& r : rows) {
    append_shortest(r.value, out);
    out += ',' + std::to_string(r.points) + ',' + std::to_string(r.posed) + ',';
    append_shortest(r.worst_mu_star, out);
    out += ',';
    append_shortest(r.mean_mu_star, out);
    out += ',';
    append_shortest(r.holding_fraction(), out);
    out += '\n';
  }
  return out;
}

}  // namespace footing
