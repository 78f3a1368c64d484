// Reading the command line's outputs back for figures: sweep and map tables (CSV, .npy), stand
// and plan documents (JSON), plan tables (CSV). The kind is told from the columns or keys.
#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "footing/paper_figures.hpp"
#include "footing/scenario.hpp"

namespace footing {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A table's columns by name, read as numbers (NaN: no value), flags (1, 0, −1: no value) or
// words, whatever the file's encoding.
class Table {
 public:
  virtual ~Table() = default;
  explicit Table(std::string name) : name_(std::move(name)) {}
  const std::vector<std::string>& columns() const { return columns_; }
  bool has(const std::string& c) const {
    return std::find(columns_.begin(), columns_.end(), c) != columns_.end();
  }
  long rows() const { return rows_; }
  virtual std::vector<double> numbers(const std::string& column) const = 0;
  virtual std::vector<signed char> flags(const std::string& column) const = 0;
  virtual std::vector<std::string> words(const std::string& column) const = 0;
  [[noreturn]] void fail(int line, const std::string& key, const std::string& rule) const {
    throw InputError(name_, line, key, rule);
  }

 protected:
  std::size_t index(const std::string& c) const {
    const auto it = std::find(columns_.begin(), columns_.end(), c);
    if (it == columns_.end()) fail(0, c, "no such column");
    return static_cast<std::size_t>(it - columns_.begin());
  }
  std::string name_;
  std::vector<std::string> columns_;
  long rows_ = 0;
};

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == sep)
      out.emplace_back();
    else
      out.back().push_back(c);
  }
  return out;
}

class CsvTable final : public Table {
 public:
  CsvTable(const std::string& bytes, const std::string& name) : Table(name) {
    std::istringstream in(bytes);
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
      ++n;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (n == 1) {
        columns_ = split(line, ',');
        continue;
      }
      if (line.empty()) continue;
      cells_.push_back(split(line, ','));
      lines_.push_back(n);
      if (cells_.back().size() != columns_.size())
        fail(n, "row",
             fmt::format("{} cells for the header's {} columns", cells_.back().size(),
                         columns_.size()));
    }
    rows_ = static_cast<long>(cells_.size());
  }
  std::vector<double> numbers(const std::string& column) const override {
    const std::size_t k = index(column);
    std::vector<double> out;
    for (std::size_t r = 0; r < cells_.size(); ++r) {
      const std::string& s = cells_[r][k];
      if (s.empty()) {
        out.push_back(kNaN);
        continue;
      }
      char* end = nullptr;
      const double v = std::strtod(s.c_str(), &end);
      if (end != s.c_str() + s.size()) fail(lines_[r], column, "'" + s + "' is not a number");
      out.push_back(v);
    }
    return out;
  }
  std::vector<signed char> flags(const std::string& column) const override {
    const std::size_t k = index(column);
    std::vector<signed char> out;
    for (std::size_t r = 0; r < cells_.size(); ++r) {
      const std::string& s = cells_[r][k];
      if (s == "true" || s == "1")
        out.push_back(1);
      else if (s == "false" || s == "0")
        out.push_back(0);
      else if (s.empty())
        out.push_back(-1);
      else
        fail(lines_[r], column, "'" + s + "' is not true or false");
    }
    return out;
  }
  std::vector<std::string> words(const std::string& column) const override {
    const std::size_t k = index(column);
    std::vector<std::string> out;
    for (const auto& row : cells_) out.push_back(row[k]);
    return out;
  }

 private:
  std::vector<std::vector<std::string>> cells_;
  std::vector<int> lines_;
};

// NumPy's .npy (format 1.0 to 3.0) holding a one-dimensional structured array of doubles ("<f8",
// ">f8"), byte strings ("|Sn") and booleans ("|b1"), as footing writes them.
class NpyTable final : public Table {
 public:
  NpyTable(const std::string& bytes, const std::string& name) : Table(name), bytes_(bytes) {
    if (bytes.size() < 10 || bytes.compare(0, 6, "\x93NUMPY") != 0)
      fail(0, "format", "not a NumPy .npy file");
    const int major = static_cast<unsigned char>(bytes[6]);
    std::size_t length = 0, start = 0;
    if (major == 1) {
      length = static_cast<unsigned char>(bytes[8]) | static_cast<unsigned char>(bytes[9]) << 8;
      start = 10;
    } else if (major == 2 || major == 3) {
      if (bytes.size() < 12) fail(0, "format", "a truncated .npy header");
      for (int i = 0; i < 4; ++i)
        length |= static_cast<std::size_t>(static_cast<unsigned char>(bytes[8 + i])) << (8 * i);
      start = 12;
    } else {
      fail(0, "format", fmt::format(".npy format version {} (1 to 3 are read)", major));
    }
    if (bytes.size() < start + length) fail(0, "format", "a truncated .npy header");
    const std::string header = bytes.substr(start, length);
    data_ = start + length;
    static const std::regex field(R"(\(\s*'([^']*)'\s*,\s*'([<>|=]?)([a-zA-Z])(\d+)'\s*\))");
    static const std::regex shape(R"('shape'\s*:\s*\(\s*(\d+)\s*,?\s*\))");
    if (header.find("'fortran_order': True") != std::string::npos)
      fail(0, "format", "a Fortran-ordered array (a structured array of records is read)");
    std::smatch m;
    if (!std::regex_search(header, m, shape))
      fail(0, "shape", "a one-dimensional array of records is read");
    rows_ = std::stol(m[1]);
    std::size_t offset = 0;
    for (auto it = std::sregex_iterator(header.begin(), header.end(), field);
         it != std::sregex_iterator(); ++it) {
      Field f{(*it)[2].str(), (*it)[3].str()[0], std::stoul((*it)[4]), offset};
      if (!((f.kind == 'f' && f.size == 8) || f.kind == 'S' || (f.kind == 'b' && f.size == 1)))
        fail(0, (*it)[1], "a field of doubles, byte strings or booleans is read");
      columns_.push_back((*it)[1]);
      fields_.push_back(f);
      offset += f.size;
    }
    if (fields_.empty()) fail(0, "descr", "a structured array of named fields is read");
    record_ = offset;
    if (bytes.size() - data_ < record_ * static_cast<std::size_t>(rows_))
      fail(0, "shape",
           fmt::format("{} records announced, {} bytes of them present", rows_,
                       bytes.size() - data_));
  }
  std::vector<double> numbers(const std::string& column) const override {
    const Field& f = typed(column, 'f', "doubles");
    const bool swap = (f.order == ">") != (std::endian::native == std::endian::big);
    std::vector<double> out;
    for (long r = 0; r < rows_; ++r) {
      std::uint64_t u;
      std::memcpy(&u, at(r, f), 8);
      if (swap) u = __builtin_bswap64(u);
      out.push_back(std::bit_cast<double>(u));
    }
    return out;
  }
  std::vector<signed char> flags(const std::string& column) const override {
    const Field& f = typed(column, 'b', "booleans");
    std::vector<signed char> out;
    for (long r = 0; r < rows_; ++r) out.push_back(*at(r, f) ? 1 : 0);
    return out;
  }
  std::vector<std::string> words(const std::string& column) const override {
    const Field& f = typed(column, 'S', "byte strings");
    std::vector<std::string> out;
    for (long r = 0; r < rows_; ++r) {
      const char* p = at(r, f);
      out.emplace_back(p, strnlen(p, f.size));
    }
    return out;
  }

 private:
  struct Field {
    std::string order;
    char kind;
    std::size_t size, offset;
  };
  const Field& typed(const std::string& column, char kind, const char* what) const {
    const Field& f = fields_[index(column)];
    if (f.kind != kind) fail(0, column, std::string("a field of ") + what + " is needed");
    return f;
  }
  const char* at(long r, const Field& f) const {
    return bytes_.data() + data_ + static_cast<std::size_t>(r) * record_ + f.offset;
  }
  const std::string& bytes_;
  std::vector<Field> fields_;
  std::size_t data_ = 0, record_ = 0;
};

SweepFigureData sweep_of(const Table& t) {
  SweepFigureData d;
  d.q = t.numbers("q");
  const auto column = [&](const char* name) {
    return t.has(name) ? t.numbers(name) : std::vector<double>{};
  };
  d.mu_star_A = column("mu_star_A");
  d.mu_star_B = column("mu_star_B");
  d.vertical_mu_required = column("vertical_mu_required");
  if (t.has("feasible")) d.feasible = t.flags("feasible");
  if (t.has("status"))
    for (const std::string& w : t.words("status")) d.posed.push_back(w.empty() ? -1 : w == "ok");
  // A .npy no-pose row says feasible false: it does not hold either, which is what is drawn.
  return d;
}

MapFigureData map_of(const Table& t) {
  MapFigureData d;
  d.key = t.columns()[0];
  const std::vector<double> value = t.numbers(d.key), q = t.numbers("q"), mu = t.numbers("mu_star");
  // The grid: the key's values outermost, each with the same q in the same order.
  for (long i = 0; i < t.rows() && (d.q.empty() || value[i] == value[0]); ++i) d.q.push_back(q[i]);
  const long nq = static_cast<long>(d.q.size());
  if (t.rows() % nq != 0)
    t.fail(0, "rows", fmt::format("{} rows are not a grid of {} q per value", t.rows(), nq));
  for (long i = 0; i < t.rows(); ++i) {
    if (i % nq == 0) {
      d.values.push_back(value[i]);
      d.mu_star.emplace_back();
    }
    if (q[i] != d.q[static_cast<std::size_t>(i % nq)] || value[i] != d.values.back())
      t.fail(0, "rows", fmt::format("row {} is not on the grid of the first {} rows", i + 1, nq));
    d.mu_star.back().push_back(mu[i]);
  }
  return d;
}

PlanFigureData plan_of(const Table& t) {
  PlanFigureData d;
  d.q = t.numbers("q");
  d.L1 = t.numbers("L1");
  d.L2 = t.numbers("L2");
  d.value = t.has("value") ? t.numbers("value") : std::vector<double>(d.q.size(), kNaN);
  for (const char* name : {"plateau", "jump"}) {
    std::vector<bool>& v = name[0] == 'p' ? d.plateau : d.jump;
    if (t.has(name))
      for (signed char f : t.flags(name)) v.push_back(f == 1);
    else
      v.assign(d.q.size(), false);
  }
  return d;
}

FigureData table_data(const Table& t) {
  const auto& c = t.columns();
  if (t.rows() == 0) t.fail(0, "rows", "no rows");
  if (t.has("q") && t.has("L1") && t.has("L2")) return plan_of(t);
  if (c.size() >= 2 && c[1] == "q" && t.has("mu_star")) return map_of(t);
  if (t.has("q") && (t.has("mu_star_A") || t.has("vertical_mu_required"))) return sweep_of(t);
  t.fail(0, "columns",
         "not a sweep (q with mu_star_A or vertical_mu_required), a map (KEY, q, ..., mu_star) "
         "or a plan (q, L1, L2)");
}

// A JSON value as a number: null (and a missing key) is NaN.
double number_at(const nlohmann::json& j, const std::string& key, const std::string& where,
                 const std::string& name, bool required) {
  const auto it = j.find(key);
  if (it == j.end() || it->is_null()) {
    if (required) throw InputError(name, 0, where + "." + key, "a number is required");
    return kNaN;
  }
  if (!it->is_number()) throw InputError(name, 0, where + "." + key, "must be a number or null");
  return it->get<double>();
}

bool flag_at(const nlohmann::json& j, const std::string& key, const std::string& where,
             const std::string& name, bool required) {
  const auto it = j.find(key);
  if ((it == j.end() || it->is_null()) && !required) return false;
  if (it == j.end() || !it->is_boolean())
    throw InputError(name, 0, where + "." + key, "must be true or false");
  return it->get<bool>();
}

// What "scenario" holds for a run without a scenario file (Scenario::source): in a report without
// "scenario_path", the built-in default.
constexpr const char* kBuiltinDefault = "built-in default";

StandFigureData stand_of(const nlohmann::json& doc, const std::string& name) {
  StandFigureData d;
  const auto& list = doc["intervals"];
  if (!list.is_array() || list.empty())
    throw InputError(name, 0, "intervals", "must be a list of at least one interval");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const auto& j = list[i];
    const std::string where = fmt::format("intervals[{}]", i);
    if (!j.is_object()) throw InputError(name, 0, where, "must be an object");
    StandBand s;
    s.from = number_at(j, "from", where, name, true);
    s.to = number_at(j, "to", where, name, true);
    s.holds = flag_at(j, "holds", where, name, true);
    if (j.contains("reason") && j["reason"].is_string()) s.reason = j["reason"].get<std::string>();
    s.mu_star_min = number_at(j, "mu_star_min", where, name, false);
    s.mu_star_max = number_at(j, "mu_star_max", where, name, false);
    if (!(s.to >= s.from)) throw InputError(name, 0, where, "needs from <= to");
    d.intervals.push_back(s);
  }
  if (doc.contains("mu")) {
    const auto& mu = doc["mu"];
    if (mu.is_number()) d.mu = mu.get<double>();
    // Per-foot friction: one line where both feet have the same coefficient.
    if (mu.is_array() && mu.size() == 2 && mu[0].is_number() && mu[0] == mu[1])
      d.mu = mu[0].get<double>();
  }
  if (doc.contains("q") && doc["q"].is_object() && doc.contains("seeds") &&
      doc["seeds"].is_number_integer()) {
    d.seeds = StandFigureData::Seeds{number_at(doc["q"], "from", "q", name, true),
                                     number_at(doc["q"], "to", "q", name, true),
                                     doc["seeds"].get<long>()};
    if (d.seeds->count < 2) throw InputError(name, 0, "seeds", "must be at least 2");
  }
  // Where it came from, for drawing μ* itself without --scenario. Older reports have no "set",
  // and no "scenario_path": there "scenario" alone names the file or the built-in default.
  if (doc.contains("scenario") && !doc["scenario"].is_null()) {
    if (!doc["scenario"].is_string())
      throw InputError(name, 0, "scenario", "must be the scenario's file name");
    d.scenario = doc["scenario"].get<std::string>();
  }
  if (doc.contains("scenario_path")) {
    const auto& path = doc["scenario_path"];
    if (!path.is_null() && !path.is_string())
      throw InputError(name, 0, "scenario_path",
                       "must be the scenario file's path, or null for the built-in default");
    if (path.is_string()) d.scenario_path = std::filesystem::path(path.get<std::string>());
    d.builtin_default = path.is_null();
  } else {
    d.builtin_default = d.scenario == kBuiltinDefault;
  }
  if (doc.contains("set") && !doc["set"].is_null()) {
    const auto& set = doc["set"];
    if (!set.is_array() ||
        !std::all_of(set.begin(), set.end(), [](const auto& s) { return s.is_string(); }))
      throw InputError(name, 0, "set", "must be a list of \"KEY=VALUE\" strings");
    for (const auto& s : set) d.set.push_back(s.get<std::string>());
  }
  return d;
}

PlanFigureData plan_of(const nlohmann::json& doc, const std::string& name) {
  PlanFigureData d;
  const auto& list = doc["plan"];
  if (!list.is_array() || list.empty())
    throw InputError(name, 0, "plan", "must be a list of at least one point");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const auto& j = list[i];
    const std::string where = fmt::format("plan[{}]", i);
    if (!j.is_object()) throw InputError(name, 0, where, "must be an object");
    d.q.push_back(number_at(j, "q", where, name, true));
    const auto legs = j.find("leg_lengths");
    if (legs == j.end() || !legs->is_array() || legs->size() != 2 || !(*legs)[0].is_number() ||
        !(*legs)[1].is_number())
      throw InputError(name, 0, where + ".leg_lengths", "must be a pair of numbers [L1, L2]");
    d.L1.push_back((*legs)[0].get<double>());
    d.L2.push_back((*legs)[1].get<double>());
    d.value.push_back(number_at(j, "value", where, name, false));
    // A plan's plateau is null or an object with its extent (a plain flag is read too).
    const auto plateau = j.find("plateau");
    d.plateau.push_back(plateau != j.end() && plateau->is_object()
                            ? true
                            : flag_at(j, "plateau", where, name, false));
    d.jump.push_back(flag_at(j, "jump", where, name, false));
    if (d.objective.empty() && j.contains("objective") && j["objective"].is_string())
      d.objective = j["objective"].get<std::string>();
  }
  return d;
}

std::string extension_of(const std::string& name) {
  const auto dot = name.rfind('.');
  std::string e = dot == std::string::npos ? "" : name.substr(dot);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

}  // namespace

FigureData read_figure_data(const std::string& bytes, const std::string& name) {
  const std::string ext = extension_of(name);
  if (ext != ".csv" && ext != ".npy" && ext != ".json")
    throw InputError(name, 0, "file", "must end in .csv, .npy or .json");
  if (bytes.empty()) throw InputError(name, 0, "file", "is empty");
  if (ext == ".csv") return table_data(CsvTable(bytes, name));
  if (ext == ".npy") return table_data(NpyTable(bytes, name));
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(bytes);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(name, 0, "JSON", fmt::format("malformed at byte {}", e.byte));
  }
  if (!doc.is_object()) throw InputError(name, 0, "JSON", "must be an object");
  if (doc.contains("intervals")) return stand_of(doc, name);
  if (doc.contains("plan")) return plan_of(doc, name);
  throw InputError(name, 0, "JSON", "not a stand report (\"intervals\") or a leg plan (\"plan\")");
}

FigureData read_figure_data(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in || std::filesystem::is_directory(file))
    throw InputError(file.string(), 0, "file", "cannot be read");
  std::ostringstream s;
  s << in.rdbuf();
  return read_figure_data(s.str(), file.string());
}

}  // namespace footing
