// A polyline terrain's CSV file (terrain.file): one point x, y per line.
#include "io/polyline_csv.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>

#include "footing/scenario.hpp"
#include "io/excerpt.hpp"
#include "io/limits.hpp"

namespace footing {
namespace {

constexpr std::string_view kBom = "\xEF\xBB\xBF";
constexpr std::string_view kBlank = " \t";

std::string_view trim(std::string_view s) {
  const auto a = s.find_first_not_of(kBlank);
  if (a == std::string_view::npos) return {};
  return s.substr(a, s.find_last_not_of(kBlank) - a + 1);
}

// The cells of a line, into `out`: split at each ';' or else each ',' (an empty cell stays one),
// or else at runs of spaces and tabs.
void cells(std::string_view line, std::vector<std::string_view>& out) {
  out.clear();
  const char sep = line.find(';') != std::string_view::npos   ? ';'
                   : line.find(',') != std::string_view::npos ? ','
                                                              : '\0';
  if (sep != '\0') {
    for (std::size_t a = 0;;) {
      const auto b = line.find(sep, a);
      out.push_back(trim(line.substr(a, b == std::string_view::npos ? b : b - a)));
      if (b == std::string_view::npos) break;
      a = b + 1;
    }
    return;
  }
  for (std::size_t a = line.find_first_not_of(kBlank); a != std::string_view::npos;) {
    const auto b = line.find_first_of(kBlank, a);
    out.push_back(line.substr(a, b == std::string_view::npos ? b : b - a));
    a = b == std::string_view::npos ? b : line.find_first_not_of(kBlank, b);
  }
}

// A whole cell read as a double (as strtod would, less hexadecimal): false when it is not one.
std::from_chars_result number(std::string_view cell, double& v) {
  if (cell.size() > 1 && cell[0] == '+' && cell[1] != '-') cell.remove_prefix(1);
  return std::from_chars(cell.data(), cell.data() + cell.size(), v);
}

bool whole_number(std::string_view cell, double& v) {
  const auto r = number(cell, v);
  return r.ec == std::errc() && r.ptr == cell.data() + cell.size();
}

// A column's name in a header: it starts with a letter (or _, or a non-ASCII character) and is
// not a number (nan and inf are numbers).
bool name(std::string_view cell) {
  if (cell.empty()) return false;
  const auto c = static_cast<unsigned char>(cell[0]);
  const bool letter = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c >= 0x80;
  double v;
  return letter && !whole_number(cell, v);
}

}  // namespace

PolylineCsv read_polyline_csv(std::string_view text, const std::string& source,
                              const std::string& key) {
  if (text.substr(0, kBom.size()) == kBom) text.remove_prefix(kBom.size());
  PolylineCsv out;
  bool header_allowed = true;
  int n = 0;
  std::vector<std::string_view> c;
  for (std::size_t pos = 0; pos < text.size();) {
    const auto end = text.find('\n', pos);
    std::string_view line = text.substr(pos, end == std::string_view::npos ? end : end - pos);
    pos = end == std::string_view::npos ? text.size() : end + 1;
    ++n;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    line = trim(line);
    if (line.empty() || line[0] == '#') continue;
    const auto fail = [&](const std::string& rule) { throw InputError(source, n, key, rule); };
    cells(line, c);
    if (header_allowed && std::all_of(c.begin(), c.end(), name)) {
      if (c.size() != 2) fail(fmt::format("a header names two columns (x, y), not {}", c.size()));
      header_allowed = false;
      continue;
    }
    header_allowed = false;
    if (std::any_of(c.begin(), c.end(), [](std::string_view cell) { return cell.empty(); }))
      fail("an empty cell; each line must be two numbers: x, y");
    if (c.size() != 2) fail(fmt::format("{} cells; each line must be two numbers: x, y", c.size()));
    double xy[2];
    for (int k = 0; k < 2; ++k) {
      const auto r = number(c[k], xy[k]);
      if (r.ec == std::errc::result_out_of_range)
        fail(fmt::format("'{}' is out of the range of a double", excerpt(c[k])));
      if (r.ec != std::errc() || r.ptr != c[k].data() + c[k].size())
        fail(fmt::format("'{}' is not a number; each line must be two numbers: x, y",
                         excerpt(c[k])));
    }
    if (out.points.size() == limits::kPolylinePoints)
      fail(fmt::format("more than {} points (docs/cli.md, Limits)", limits::kPolylinePoints));
    out.points.emplace_back(xy[0], xy[1]);
    out.lines.push_back(n);
  }
  return out;
}

}  // namespace footing
