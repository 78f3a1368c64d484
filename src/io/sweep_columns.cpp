// The sweep's columns (one table for CSV and .npy), their writers for blocks of rows, and the map's
// points: what footing sweep and footing map write (docs/cli.md).
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "footing/output.hpp"
#include "footing/sweep.hpp"
#include "io/force_components.hpp"
#include "io/shortest_text.hpp"

namespace footing {

using ojson = nlohmann::ordered_json;

namespace {

// A native double in a .npy field type.
constexpr std::string_view kNpyDouble = std::endian::native == std::endian::little ? "<f8" : ">f8";

// The sweep's columns, in file order: each a number (NaN: missing), a word of at most `width`
// bytes, or a flag, and the part of the analysis that fills it. CSV and .npy write the same cells
// from this one table.
using Kind = CellKind;
enum class Part : unsigned char {
  pose,
  mu_star,
  lambda_interval,
  support,
  derivatives,
  critical_tilt
};
// A word column's text for each code (the enum's value).
using WordOf = std::string_view (*)(int);
template <class Enum>
constexpr WordOf word_of = [](int code) { return to_string(static_cast<Enum>(code)); };
struct ColumnSpec {
  std::string_view name;
  Kind kind;
  int width = 0;           // bytes of a word's field in a .npy record
  Part part = Part::pose;  // the pose, or the statics' line of equilibria and vertical solution
  WordOf word = nullptr;   // a word column's text of a code
};
constexpr Kind N = Kind::number, W = Kind::word, F = Kind::flag;
constexpr Part kMu = Part::mu_star, kInterval = Part::lambda_interval, kSupport = Part::support,
               kDerivatives = Part::derivatives, kTilt = Part::critical_tilt;
constexpr std::array<ColumnSpec, 34> kColumns = {
    {{"q", N},
     {"status", W, 7, Part::pose, word_of<PoseStatus>},
     {"pitch", N},
     {"com_x", N},
     {"com_y", N},
     {"foot_A_x", N},
     {"foot_A_y", N},
     {"contact_B_feature", W, 5, Part::pose, word_of<Feature>},
     {"contact_B_x", N},
     {"contact_B_y", N},
     {"body_contact", F},
     {"seed_case", W, 9, Part::pose, word_of<SeedCase>},
     {"vertical_N_A", N},
     {"vertical_f_A", N},
     {"vertical_N_B", N},
     {"vertical_f_B", N},
     {"vertical_mu_required", N},
     {"mu_star_A", N, 0, kMu},
     {"mu_star_B", N, 0, kMu},
     {"lambda_at_mu_star", N, 0, kMu},
     {"mu_star_N_A", N, 0, kMu},
     {"mu_star_f_A", N, 0, kMu},
     {"mu_star_N_B", N, 0, kMu},
     {"mu_star_f_B", N, 0, kMu},
     {"feasible", F, 0, kInterval},
     {"lambda_lo", N, 0, kInterval},
     {"lambda_hi", N, 0, kInterval},
     {"support_lo", N, 0, kSupport},
     {"support_hi", N, 0, kSupport},
     {"margin", N, 0, kSupport},
     {"dV", N, 0, kDerivatives},
     {"d2V", N, 0, kDerivatives},
     {"tilt_down", N, 0, kTilt},
     {"tilt_up", N, 0, kTilt}}};
constexpr std::size_t kColumnCount = kColumns.size();

// One analysis's cells, by column. A missing cell: NaN, code −1.
struct Cells {
  std::array<double, kColumnCount> number;
  std::array<std::int8_t, kColumnCount> code;  // a word's enum value, a flag's 0 or 1
};

// Fills the cells in column order; each put checks the column's kind, so the table and this
// order cannot drift apart unnoticed.
class CellWriter {
 public:
  explicit CellWriter(Cells& c) : c_(c) {}
  [[gnu::always_inline]] void number(double v) { c_.number[next(Kind::number)] = v; }
  [[gnu::always_inline]] void number(const std::optional<double>& v) { number(v ? *v : kNaN); }
  template <class Enum>
  [[gnu::always_inline]] void word(Enum w) {
    c_.code[next(Kind::word)] = static_cast<std::int8_t>(w);
  }
  [[gnu::always_inline]] void flag(bool f) { c_.code[next(Kind::flag)] = f ? 1 : 0; }
  // The remaining cells missing.
  void rest_missing() {
    for (; k_ < kColumnCount; ++k_) c_.number[k_] = kNaN, c_.code[k_] = -1;
  }
  void finish() const {
    if (k_ != kColumnCount)
      throw std::logic_error(fmt::format("sweep row: {} cells for {} columns", k_, kColumnCount));
  }

 private:
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  std::size_t next(Kind kind) {
    if (k_ >= kColumnCount || kColumns[k_].kind != kind) [[unlikely]]
      mismatch(k_);
    return k_++;
  }
  [[noreturn, gnu::cold, gnu::noinline]] static void mismatch(std::size_t k) {
    throw std::logic_error(fmt::format("sweep row: cell {} does not match its column", k));
  }
  Cells& c_;
  std::size_t k_ = 0;
};

void fill_cells(const Analysis& a, Cells& cells) {
  CellWriter w(cells);
  const Pose& p = a.pose;
  w.number(p.q);
  w.word(p.status);
  if (p.status != PoseStatus::ok) {
    w.rest_missing();
    return;
  }
  w.number(p.pitch);
  w.number(p.com_W.x());
  w.number(p.com_W.y());
  w.number(p.feet_W[0].x());
  w.number(p.feet_W[0].y());
  w.word(p.contacts[1].feature);
  w.number(p.contacts[1].point_W.x());
  w.number(p.contacts[1].point_W.y());
  w.flag(p.body_contact);
  w.word(p.seed_case);
  const Statics& s = *a.statics;
  const auto forces = [&](const std::optional<std::array<Vec2, 2>>& f)
      __attribute__((always_inline)) {
    for (int i = 0; i < 2; ++i) {
      const auto nt = f ? std::optional(components(p.contacts[i], (*f)[i])) : std::nullopt;
      w.number(nt ? std::optional(nt->first) : std::nullopt);
      w.number(nt ? std::optional(nt->second) : std::nullopt);
    }
  };
  forces(s.vertical_defined ? s.particular : std::nullopt);
  w.number(s.vertical_mu_required);
  w.number(s.mu_star ? std::optional((*s.mu_star)[0]) : std::nullopt);
  w.number(s.mu_star ? std::optional((*s.mu_star)[1]) : std::nullopt);
  w.number(s.lambda_at_mu_star);
  forces(s.mu_star_forces);
  w.flag(s.feasible);
  w.number(s.lambda_lo);
  w.number(s.lambda_hi);
  w.number(s.support_interval ? s.support_interval->lo : std::nullopt);
  w.number(s.support_interval ? s.support_interval->hi : std::nullopt);
  w.number(s.margin);
  w.number(a.dV);
  w.number(a.d2V);
  w.number(s.critical_tilt_down);
  w.number(s.critical_tilt_up);
  w.finish();
}

// The shortest text that reads back to the same double, std::to_chars's (io::put_shortest). −0 is
// written 0 (−0 + 0.0 is +0).
void append_shortest(double v, std::string& out) {
  char buf[io::kShortestRoom];
  out.append(buf, io::put_shortest(v + 0.0, buf));
}

// The chosen columns' indices: all of them, in order, when none were chosen.
const std::vector<int>& chosen(const SweepColumns& columns) {
  static const std::vector<int> all = [] {
    std::vector<int> v(kColumnCount);
    for (std::size_t k = 0; k < kColumnCount; ++k) v[k] = static_cast<int>(k);
    return v;
  }();
  return columns.index.empty() ? all : columns.index;
}

// The chosen columns' names, comma-separated.
std::string names_of(const SweepColumns& columns) {
  std::string s;
  for (int k : chosen(columns)) {
    if (!s.empty()) s += ',';
    s += kColumns[static_cast<std::size_t>(k)].name;
  }
  return s;
}

// Bytes of a column's field in a .npy record.
constexpr std::size_t field_size(const ColumnSpec& c) {
  return c.kind == Kind::number ? sizeof(double)
         : c.kind == Kind::word ? static_cast<std::size_t>(c.width)
                                : 1;
}

// The .npy field type of a column: native doubles, byte strings, one-byte booleans.
std::string npy_type(const ColumnSpec& c) {
  switch (c.kind) {
    case Kind::number:
      return std::string(kNpyDouble);
    case Kind::word:
      return fmt::format("|S{}", c.width);
    case Kind::flag:
      return "|b1";
  }
  return "";
}

const ColumnSpec& column(int k) { return kColumns[static_cast<std::size_t>(k)]; }

// A word of at most `width` bytes into a zeroed field of that width.
void put_word(const ColumnSpec& c, std::string_view word, char* p) {
  if (word.size() > static_cast<std::size_t>(c.width)) [[unlikely]]
    throw std::logic_error(fmt::format("npy field {} is narrower than '{}'", c.name, word));
  if (!word.empty()) std::memcpy(p, word.data(), word.size());
}

}  // namespace

int sweep_column_count() { return static_cast<int>(kColumnCount); }

SweepColumnInfo sweep_column(int k) { return {column(k).name, column(k).kind}; }

std::string_view sweep_word(int k, int code) {
  return code < 0 || !column(k).word ? std::string_view() : column(k).word(code);
}

SweepColumns parse_sweep_columns(const std::string& names) {
  SweepColumns c;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = names.find(',', start);
    const std::string_view name = std::string_view(names).substr(
        start, comma == std::string::npos ? std::string::npos : comma - start);
    const auto it = std::find_if(kColumns.begin(), kColumns.end(),
                                 [&](const ColumnSpec& s) { return s.name == name; });
    if (it == kColumns.end())
      throw std::invalid_argument(
          fmt::format("has no column '{}'; the columns are {}", name, names_of({})));
    c.index.push_back(static_cast<int>(it - kColumns.begin()));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return c;
}

AnalysisOptions analysis_for_columns(const SweepColumns& columns) {
  AnalysisOptions o;
  o.derivatives = false;
  StaticsParts& p = o.statics.parts;
  // No sweep column holds a leg load.
  p = {.mu_star = false,
       .lambda_interval = false,
       .support = false,
       .leg_loads = false,
       .critical_tilt = false};
  for (int k : chosen(columns)) switch (column(k).part) {
      case Part::pose:
        break;
      case Part::mu_star:
        p.mu_star = true;
        break;
      case Part::lambda_interval:
        p.lambda_interval = true;
        break;
      case Part::support:
        p.support = true;
        break;
      case Part::derivatives:
        o.derivatives = true;
        break;
      case Part::critical_tilt:
        p.critical_tilt = true;
        break;
    }
  return o;
}

SweepLayout sweep_layout(const SweepColumns& columns) {
  SweepLayout l;
  for (int k : chosen(columns)) {
    l.columns.push_back(k);
    l.slot.push_back(column(k).kind == Kind::number ? l.numbers++ : l.codes++);
  }
  return l;
}

void fill_sweep_row(const Analysis& a, const SweepLayout& layout, double* numbers,
                    std::int8_t* codes) {
  Cells cells;
  fill_cells(a, cells);
  for (std::size_t j = 0; j < layout.columns.size(); ++j) {
    const auto k = static_cast<std::size_t>(layout.columns[j]);
    const auto slot = static_cast<std::size_t>(layout.slot[j]);
    if (kColumns[k].kind == Kind::number)
      numbers[slot] = cells.number[k];
    else
      codes[slot] = cells.code[k];
  }
}

std::string csv_header(const SweepColumns& columns) { return names_of(columns) + '\n'; }

void append_csv_rows(const SweepBlock& b, std::string& out) {
  // The rows go straight into room made once for the block at the most a row can take (a number's
  // longest text, a word's field, "false", the commas), cut to what was written at the end.
  const SweepLayout& l = *b.layout;
  std::size_t most = 1;
  for (int k : l.columns) {
    const ColumnSpec& c = column(k);
    most += 1 + (c.kind == Kind::number ? io::kShortestMax
                 : c.kind == Kind::word ? static_cast<std::size_t>(c.width)
                                        : 5);
  }
  const std::size_t at = out.size();
  out.resize(at + most * static_cast<std::size_t>(b.rows) + io::kShortestRoom);
  char* const start = out.data() + at;
  char* p = start;
  for (long r = 0; r < b.rows; ++r) {
    for (std::size_t j = 0; j < l.columns.size(); ++j) {
      if (j > 0) *p++ = ',';
      const ColumnSpec& c = column(l.columns[j]);
      if (c.kind == Kind::number) {
        const double v = b.number(r, l.slot[j]);  // −0 is written 0
        if (std::isfinite(v)) p = io::put_shortest(v + 0.0, p);
        continue;
      }
      const int code = b.code(r, l.slot[j]);
      if (code < 0) continue;  // a missing cell is empty
      const std::string_view word = c.kind == Kind::word ? c.word(code)
                                    : code               ? std::string_view("true")
                                                         : "false";
      std::memcpy(p, word.data(), word.size());
      p += word.size();
    }
    *p++ = '\n';
  }
  out.resize(at + static_cast<std::size_t>(p - start));
}

namespace {

template <class T>
void append_bytes(const T& v, std::string& out) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &v, sizeof bytes);
  out.append(bytes, sizeof bytes);
}

// Appends rows × `size` zero bytes (a word's padding) and returns where they start.
char* append_zeros(std::string& out, std::size_t size) {
  const std::size_t at = out.size();
  out.resize(at + size);
  return out.data() + at;
}

}  // namespace

// NumPy's format 1.0: magic, version, the header's length (two bytes, little-endian), then a
// Python dict literal padded with spaces and ended by a newline to a multiple of 64 bytes. `fields`
// lists the structured array's fields, ('name', 'type') each.
std::string npy_structured_header(const std::vector<std::pair<std::string, std::string>>& fields,
                                  long rows) {
  std::string descr;
  for (const auto& [name, type] : fields) {
    if (name.find_first_of("'\\") != std::string::npos)
      throw std::invalid_argument("a field name with a quote or backslash");
    descr += fmt::format("{}('{}', '{}')", descr.empty() ? "" : ", ", name, type);
  }
  std::string dict =
      fmt::format("{{'descr': [{}], 'fortran_order': False, 'shape': ({},), }}", descr, rows);
  constexpr std::size_t kPrefix = 10;  // magic (6), version (2), length (2)
  dict.append(63 - (kPrefix + dict.size()) % 64, ' ');
  dict += '\n';
  if (dict.size() > 65535) throw std::logic_error("npy header longer than format 1.0 allows");
  std::string out = "\x93NUMPY";
  out += '\x01';
  out += '\x00';
  out += static_cast<char>(dict.size() & 0xff);
  out += static_cast<char>(dict.size() >> 8);
  return out + dict;
}

std::string npy_header(const SweepColumns& columns, long rows) {
  std::vector<std::pair<std::string, std::string>> fields;
  for (int k : chosen(columns))
    fields.emplace_back(std::string(column(k).name), npy_type(column(k)));
  return npy_structured_header(fields, rows);
}

void append_npy_records(const SweepBlock& b, std::string& out) {
  const SweepLayout& l = *b.layout;
  std::size_t record = 0;
  for (int k : l.columns) record += field_size(column(k));
  char* p = append_zeros(out, record * static_cast<std::size_t>(b.rows));
  for (long r = 0; r < b.rows; ++r)
    for (std::size_t j = 0; j < l.columns.size(); ++j) {
      const ColumnSpec& c = column(l.columns[j]);
      if (c.kind == Kind::number) {
        const double v = b.number(r, l.slot[j]);  // −0 is written 0
        std::memcpy(p, &v, sizeof v);
      } else if (c.kind == Kind::word) {
        const int code = b.code(r, l.slot[j]);
        if (code >= 0) put_word(c, c.word(code), p);
      } else {
        *p = b.code(r, l.slot[j]) == 1 ? 1 : 0;
      }
      p += field_size(c);
    }
}

void append_json_rows(const Model& model, const SweepBlock& b, std::string& out) {
  for (long r = 0; r < b.rows; ++r) {
    if (b.first + r > 0) out += ",\n";
    out += to_json(model, b.analyses[static_cast<std::size_t>(r)]).dump();
  }
}

namespace {

// One analysis as a block of one row of `columns`, written by `append`.
template <class Append>
void append_one(const Analysis& a, std::string& out, const SweepColumns& columns, Append append) {
  const SweepLayout layout = sweep_layout(columns);
  SweepBlock b{.first = 0,
               .rows = 1,
               .layout = &layout,
               .numbers = std::vector<double>(static_cast<std::size_t>(layout.numbers)),
               .codes = std::vector<std::int8_t>(static_cast<std::size_t>(layout.codes)),
               .analyses = {}};
  fill_sweep_row(a, layout, b.numbers.data(), b.codes.data());
  append(b, out);
}

}  // namespace

void append_csv_row(const Analysis& a, std::string& out, const SweepColumns& columns) {
  append_one(a, out, columns, append_csv_rows);
}

void append_npy_record(const Analysis& a, std::string& out, const SweepColumns& columns) {
  append_one(a, out, columns, append_npy_records);
}

AnalysisOptions analysis_for_map() {
  AnalysisOptions o = analysis_for_mu_star();
  o.statics.parts.lambda_interval = o.statics.parts.support = true;
  return o;
}

AnalysisOptions analysis_for_mu_star() {
  AnalysisOptions o;
  o.derivatives = false;
  o.statics.parts = {.mu_star = true,
                     .lambda_interval = false,
                     .support = false,
                     .leg_loads = false,
                     .critical_tilt = false};
  return o;
}

MapPoint map_point(double value, const Analysis& a) {
  MapPoint p;
  p.value = value;
  p.q = a.pose.q;
  p.status = a.pose.status;
  if (a.pose.status == PoseStatus::ok) {
    p.contact_B_feature = a.pose.contacts[1].feature;
    p.body_contact = a.pose.body_contact;
  }
  if (!a.statics) return p;
  const Statics& s = *a.statics;
  const auto or_nan = [](const std::optional<double>& v) {
    return v ? *v : std::numeric_limits<double>::quiet_NaN();
  };
  p.mu_star = or_nan(s.mu_star_factor);
  p.margin = or_nan(s.margin);
  p.vertical_mu_required = or_nan(s.vertical_mu_required);
  p.feasible = s.feasible;
  return p;
}

namespace {

// A map point's cell after the varied key's: its column and its value, a number (NaN: missing),
// a word or a flag.
struct MapCell {
  ColumnSpec column;
  double number = 0;
  std::string_view word = {};
  bool flag = false;
};

// The map's columns, each named once with its value in p: the CSV header and rows, the JSON
// objects and the .npy descr and records are all written from these.
std::array<MapCell, 8> map_cells(const MapPoint& p) {
  return {{{{"q", N, 0}, p.q},
           {{"status", W, 7}, 0, to_string(p.status)},
           {{"mu_star", N, 0}, p.mu_star},
           {{"feasible", F, 0}, 0, {}, p.feasible},
           {{"margin", N, 0}, p.margin},
           {{"vertical_mu_required", N, 0}, p.vertical_mu_required},
           {{"contact_B_feature", W, 5},
            0,
            p.contact_B_feature ? to_string(*p.contact_B_feature) : std::string_view()},
           {{"body_contact", F, 0}, 0, {}, p.body_contact}}};
}

}  // namespace

std::string map_csv_header(const std::string& key) {
  std::string out = key;
  for (const MapCell& c : map_cells({})) out += fmt::format(",{}", c.column.name);
  return out + '\n';
}

void append_map_csv_row(const MapPoint& p, std::string& out) {
  append_shortest(p.value, out);
  for (const MapCell& c : map_cells(p)) {
    out += ',';
    switch (c.column.kind) {
      case Kind::number:  // a missing value is an empty cell
        if (std::isfinite(c.number)) append_shortest(c.number, out);
        break;
      case Kind::word:
        out += c.word;
        break;
      case Kind::flag:
        out += c.flag ? "true" : "false";
        break;
    }
  }
  out += '\n';
}

nlohmann::ordered_json to_json(const MapPoint& p) {
  ojson j = {{"value", p.value}};
  for (const MapCell& c : map_cells(p)) {
    ojson& v = j[std::string(c.column.name)];
    switch (c.column.kind) {
      case Kind::number:
        v = std::isfinite(c.number) ? ojson(c.number) : ojson();
        break;
      case Kind::word:  // an empty word: no such thing (no contact without a pose)
        v = c.word.empty() ? ojson() : ojson(c.word);
        break;
      case Kind::flag:
        v = c.flag;
        break;
    }
  }
  return j;
}

std::string map_npy_header(const std::string& key, long rows) {
  std::vector<std::pair<std::string, std::string>> fields = {{key, std::string(kNpyDouble)}};
  for (const MapCell& c : map_cells({}))
    fields.emplace_back(std::string(c.column.name), npy_type(c.column));
  return npy_structured_header(fields, rows);
}

void append_map_npy_record(const MapPoint& p, std::string& out) {
  append_bytes(p.value, out);
  for (const MapCell& c : map_cells(p)) {
    switch (c.column.kind) {
      case Kind::number:
        append_bytes(c.number, out);
        break;
      case Kind::word:
        if (c.word.size() > static_cast<std::size_t>(c.column.width)) [[unlikely]]
          throw std::logic_error(
              fmt::format("npy field {} is narrower than '{}'", c.column.name, c.word));
        out += c.word;
        out.append(static_cast<std::size_t>(c.column.width) - c.word.size(), '\0');
        break;
      case Kind::flag:
        out += c.flag ? '\x01' : '\x00';
        break;
    }
  }
}

}  // namespace footing
