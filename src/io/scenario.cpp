// Scenario files: YAML → ModelSpec through one list of fields (parsing, messages and docs).
// Longer than one idea usually takes: fields(), the one list of every key with its reader, must
// stay in one place so that parsing, messages and docs/scenario.md cannot drift apart.
#include "footing/scenario.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <tuple>

#include "footing/error.hpp"
#include "io/excerpt.hpp"
#include "io/fields.hpp"
#include "io/input_file.hpp"
#include "io/limits.hpp"
#include "io/polyline_csv.hpp"
#include "io/yaml_reader.hpp"
#include "numeric/text.hpp"

namespace footing {

namespace {

constexpr std::size_t kRuleBytes = 400;

// "source:line: key: rule", or "source: key: rule" when the line is not known.
std::string located(const std::string& source, int line, const std::string& key,
                    const std::string& rule) {
  const std::string where = line > 0 ? fmt::format("{}:{}", source, line) : source;
  return key.empty() ? fmt::format("{}: {}", where, rule)
                     : fmt::format("{}: {}: {}", where, key, rule);
}

}  // namespace

// Every part on one line and of bounded length, whatever input it quotes.
InputError::InputError(std::string source, int line, std::string key, std::string rule)
    : std::runtime_error(
          located(excerpt(source, 256), line, excerpt(key), excerpt(rule, kRuleBytes))),
      source_(excerpt(source, 256)),
      key_(excerpt(key)),
      rule_(excerpt(rule, kRuleBytes)),
      line_(line) {}

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// A value given for a key, and where it was given.
struct Given {
  YAML::Node node;
  std::string source;
  int line = 0;
  // The point list the value reads as, once read (a ScenarioSource's file keys): not read again.
  std::shared_ptr<const std::vector<Vec2>> points;
};

// The CSV file a polyline's points were read from, and each point's line in it.
struct CsvOrigin {
  std::string path;
  std::vector<int> lines;
};

struct Reader {
  const std::string& key;
  const Given& g;
  const std::filesystem::path& dir;
  CsvOrigin* csv = nullptr;  // where csv_points() records its file's lines

  [[noreturn]] void fail(const std::string& rule) const {
    throw InputError(g.source, g.line, key, rule);
  }
  double number() const {
    if (!g.node.IsScalar()) fail("must be a number");
    try {
      return g.node.as<double>();
    } catch (const YAML::Exception&) {
      fail(fmt::format("must be a number, not '{}'", excerpt(g.node.Scalar())));
    }
  }
  static double number_in(const YAML::Node& n, const Reader& r, const char* what) {
    if (!n.IsScalar()) r.fail(what);
    try {
      return n.as<double>();
    } catch (const YAML::Exception&) {
      r.fail(what);
    }
  }
  int integer() const {
    const double v = number();
    if (v != std::floor(v) || std::abs(v) > 1e9) fail("must be a whole number");
    return static_cast<int>(v);
  }
  std::string text() const {
    if (!g.node.IsScalar()) fail("must be a word");
    return g.node.Scalar();
  }
  // A number for both feet, or [foot A, foot B].
  std::array<double, 2> pair() const {
    if (key == "robot.com_offset" && !g.node.IsSequence())
      fail("must be a vector [along, normal] of two numbers (m), not one number");
    if (g.node.IsScalar()) {
      const double v = number();
      return {v, v};
    }
    if (!g.node.IsSequence() || g.node.size() != 2)
      fail("must be a number or a pair [foot A, foot B]");
    const char* what = "must be a number or a pair of numbers [foot A, foot B]";
    return {number_in(g.node[0], *this, what), number_in(g.node[1], *this, what)};
  }
  std::vector<Vec2> pairs(const char* what) const {
    if (g.points) return *g.points;
    if (!g.node.IsSequence()) fail(what);
    std::vector<Vec2> out;
    for (const auto& p : g.node) {
      if (!p.IsSequence() || p.size() != 2) fail(what);
      out.emplace_back(number_in(p[0], *this, what), number_in(p[1], *this, what));
    }
    return out;
  }
  std::vector<Vec2> csv_points() const {
    if (g.points) return *g.points;
    const std::filesystem::path path = dir / text();
    std::string bytes;
    try {
      bytes = read_input_file(path, limits::kCsvBytes);
    } catch (const UnreadableFile& e) {
      fail(fmt::format("cannot read the file '{}': {}", path.string(), e.what()));
    }
    PolylineCsv read = read_polyline_csv(bytes, path.string(), key);
    if (csv) *csv = {path.string(), std::move(read.lines)};
    return std::move(read.points);
  }
};

struct Field {
  FieldDoc doc;
  std::vector<std::string> types;  // terrain types it applies to; empty: any
  std::function<void(ModelSpec&, const Reader&)> apply;
  // Per-foot pairs: sets one foot's value (0: A, 1: B), so that KEY[0] and KEY[1] can.
  std::function<void(ModelSpec&, int, double)> set_foot;
};

// Applies `f(spec, value)` to the terrain spec in the variant when it has that member.
template <class F>
std::function<void(ModelSpec&, const Reader&)> on_terrain(F f) {
  return [f](ModelSpec& m, const Reader& r) { std::visit([&](auto& s) { f(s, r); }, m.terrain); };
}

std::string num(double v) { return fmt::format("{}", v); }
std::string deg(double rad) { return fmt::format("{}", std::round(rad / kDeg * 1e9) / 1e9); }

const std::vector<Field>& fields() {
  static const std::vector<Field> list = [] {
    const RobotSpec r;
    const ZigzagSpec z;
    const ZigzagFourierSpec zf;
    const SinusoidSpec s;
    const CylindersSpec c;
    const SlopeSpec sl;
    std::vector<Field> f;
    const auto add = [&](FieldDoc d, std::vector<std::string> types, auto apply) {
      f.push_back({std::move(d), std::move(types), apply, {}});
    };
    // `member`: a pair of numbers, or of optional ones (the kinetic friction's).
    const auto add_pair = [&](FieldDoc d, auto member) {
      f.push_back({std::move(d),
                   {},
                   [member](ModelSpec& m, const Reader& v) {
                     const std::array<double, 2> p = v.pair();
                     (m.robot.*member)[0] = p[0], (m.robot.*member)[1] = p[1];
                   },
                   [member](ModelSpec& m, int foot, double value) {
                     (m.robot.*member)[static_cast<std::size_t>(foot)] = value;
                   }});
    };
    add({"q", "number", "m", "0", "",
         "Where foot A stands (its x) when the command line gives no --q."},
        {}, [](ModelSpec&, const Reader&) {});
    const DynamicsOptions dyn;
    add({"dynamics.rtol", "number", "", num(dyn.rtol), "",
         "Relative tolerance of the integrator (simulate)."},
        {}, [](ModelSpec&, const Reader&) {});
    add({"dynamics.atol", "number", "m, m/s", num(dyn.atol), "",
         "Absolute tolerance of the integrator (simulate)."},
        {}, [](ModelSpec&, const Reader&) {});
    add({"dynamics.max_step", "number", "s", num(dyn.max_step), "",
         "Largest integration step (simulate)."},
        {}, [](ModelSpec&, const Reader&) {});
    add({"dynamics.t_end", "number", "s", "0", "",
         "How long the report simulates this case from the rest pose at q (0: no simulation)."},
        {}, [](ModelSpec&, const Reader&) {});
    add({"dynamics.v0", "number", "m/s", "0", "", "q̇ at the start of the report's simulation."}, {},
        [](ModelSpec&, const Reader&) {});
    add({"gravity", "number", "m/s²", "9.81", "", "Gravitational acceleration g, acting along −y."},
        {}, [](ModelSpec& m, const Reader& v) { m.gravity = v.number(); });
    add({"robot.spine_length", "number", "m", num(r.spine_length), "", "Ls: hip H1 to hip H2."}, {},
        [](ModelSpec& m, const Reader& v) { m.robot.spine_length = v.number(); });
    add_pair({"robot.leg_lengths", "pair", "m",
              fmt::format("[{}, {}]", r.leg_lengths[0], r.leg_lengths[1]), "",
              "L1 (rear leg, foot A) and L2 (front leg, foot B), hip to tip."},
             &RobotSpec::leg_lengths);
    add_pair({"robot.leg_min", "pair", "m", num(r.leg_min[0]), "", "Shortest length of each leg."},
             &RobotSpec::leg_min);
    add_pair({"robot.leg_max", "pair", "m", num(r.leg_max[0]), "", "Longest length of each leg."},
             &RobotSpec::leg_max);
    add({"robot.mass", "number", "kg", num(r.mass), "", "Total mass m."}, {},
        [](ModelSpec& m, const Reader& v) { m.robot.mass = v.number(); });
    add_pair({"robot.com_offset", "pair", "m", "[0, 0]", "",
              "Centre of mass from the spine's middle: along the spine, along the spine normal "
              "(the seed's d)."},
             &RobotSpec::com_offset);
    add({"robot.inertia", "number", "kg·m²", "m·Ls²/12", "",
         "Moment of inertia I_G about the centre of mass."},
        {}, [](ModelSpec& m, const Reader& v) { m.robot.inertia = v.number(); });
    add_pair({"robot.friction.static", "pair", "", num(r.mu_static[0]), "",
              "Static friction coefficient μ_s: one for both feet, or [foot A, foot B]."},
             &RobotSpec::mu_static);
    add_pair(
        {"robot.friction.kinetic", "pair", "", num(kDefaultMuKinetic), "",
         "Kinetic friction coefficient μ_k ≤ μ_s: one for both feet, or [foot A, foot B]. A foot "
         "not given one has μ_k = min(0.5, μ_s), whatever sets μ_s (file, --set, map --vary)."},
        &RobotSpec::mu_kinetic);
    add({"terrain.type", "text", "", "slope", "",
         "flat, slope, zigzag, zigzag_fourier, sinusoid, cylinders or polyline."},
        {}, [](ModelSpec&, const Reader&) {});
    const auto angle = [](auto& t, double v) {
      if constexpr (requires { t.angle; }) t.angle = v;
    };
    add({"terrain.angle_deg", "number", "deg",
         fmt::format("{} (slope), {} (zigzag)", deg(sl.angle), deg(z.angle)),
         "slope, zigzag, zigzag_fourier",
         "θ: the slope's angle, or the zig-zag faces' angle. Or `angle` in rad."},
        {"slope", "zigzag", "zigzag_fourier"},
        on_terrain([angle](auto& t, const Reader& v) { angle(t, v.number() * kDeg); }));
    add({"terrain.angle", "number", "rad", "", "slope, zigzag, zigzag_fourier",
         "θ in radians (instead of angle_deg)."},
        {"slope", "zigzag", "zigzag_fourier"},
        on_terrain([angle](auto& t, const Reader& v) { angle(t, v.number()); }));
    add({"terrain.half_base", "number", "m", num(z.half_base), "zigzag, zigzag_fourier",
         "r: half the base of each triangle."},
        {"zigzag", "zigzag_fourier"}, on_terrain([](auto& t, const Reader& v) {
          if constexpr (requires { t.half_base; }) t.half_base = v.number();
        }));
    add({"terrain.gap", "number", "m", fmt::format("{} (zigzag), {} (cylinders)", z.gap, c.gap),
         "zigzag, zigzag_fourier, cylinders",
         "d: flat ground between neighbouring triangles or discs."},
        {"zigzag", "zigzag_fourier", "cylinders"}, on_terrain([](auto& t, const Reader& v) {
          if constexpr (requires { t.gap; }) t.gap = v.number();
        }));
    add({"terrain.harmonics", "integer", "", num(zf.harmonics), "zigzag_fourier",
         "N: the last harmonic kept."},
        {"zigzag_fourier"}, on_terrain([](auto& t, const Reader& v) {
          if constexpr (requires { t.harmonics; }) t.harmonics = v.integer();
        }));
    add({"terrain.amplitude", "number", "m", num(s.amplitude), "sinusoid",
         "A in h = A·sin(2πx/T + φ) + B."},
        {"sinusoid"}, on_terrain([](auto& t, const Reader& v) {
          if constexpr (requires { t.amplitude; }) t.amplitude = v.number();
        }));
    add({"terrain.period", "number", "m", num(s.period), "sinusoid", "T, the wavelength."},
        {"sinusoid"}, on_terrain([](auto& t, const Reader& v) {
          if constexpr (requires { t.period; }) t.period = v.number();
        }));
    const auto phase = [](auto& t, double v) {
      if constexpr (requires { t.phase; }) t.phase = v;
    };
    add({"terrain.phase_deg", "number", "deg", "0", "sinusoid", "φ. Or `phase` in rad."},
        {"sinusoid"},
        on_terrain([phase](auto& t, const Reader& v) { phase(t, v.number() * kDeg); }));
    add({"terrain.phase", "number", "rad", "", "sinusoid", "φ in radians (instead of phase_deg)."},
        {"sinusoid"}, on_terrain([phase](auto& t, const Reader& v) { phase(t, v.number()); }));
    add({"terrain.offset", "number", "m", num(s.offset), "sinusoid",
         "B, the mean height (the seed: A/2)."},
        {"sinusoid"}, on_terrain([](auto& t, const Reader& v) {
          if constexpr (requires { t.offset; }) t.offset = v.number();
        }));
    add({"terrain.radius", "number", "m", num(c.radius), "cylinders",
         "r of identical half-discs centred every 2r + gap, one on x = 0."},
        {"cylinders"}, on_terrain([](auto& t, const Reader& v) {
          if constexpr (requires { t.radius; }) t.radius = v.number();
        }));
    add({"terrain.discs", "discs", "m", "none", "cylinders",
         "Instead of identical discs: [[centre, radius], ...], each standing on y = 0."},
        {"cylinders"}, on_terrain([](auto& t, const Reader& v) {
          if constexpr (requires { t.discs; }) {
            t.discs.clear();
            for (const Vec2& p : v.pairs("must be a list of [centre, radius] pairs"))
              t.discs.push_back({p.x(), p.y()});
          }
        }));
    add({"terrain.points", "points", "m", "a step", "polyline",
         "[[x, y], ...] with x non-decreasing; equal x make a vertical face."},
        {"polyline"}, on_terrain([](auto& t, const Reader& v) {
          if constexpr (requires { t.points; })
            t.points = v.pairs("must be a list of [x, y] pairs");
        }));
    add({"terrain.file", "path", "", "none", "polyline",
         "A CSV file of x, y lines (instead of points), relative to the scenario file."},
        {"polyline"}, on_terrain([](auto& t, const Reader& v) {
          if constexpr (requires { t.points; }) t.points = v.csv_points();
        }));
    return f;
  }();
  return list;
}

TerrainSpec default_terrain(const std::string& type) {
  if (type == "flat") return FlatSpec{};
  if (type == "slope") return SlopeSpec{};
  if (type == "zigzag") return ZigzagSpec{};
  if (type == "zigzag_fourier") return ZigzagFourierSpec{};
  if (type == "sinusoid") return SinusoidSpec{};
  if (type == "cylinders") return CylindersSpec{};
  if (type == "polyline") return PolylineSpec{};
  throw std::invalid_argument(type);
}

// The default terrain of the type a value names.
TerrainSpec terrain_of(const Reader& r) {
  const std::string type = r.text();
  try {
    return default_terrain(type);
  } catch (const std::invalid_argument&) {
    r.fail(fmt::format(
        "unknown terrain type '{}'; one of flat, slope, zigzag, zigzag_fourier, sinusoid, "
        "cylinders, polyline",
        excerpt(type)));
  }
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string nearest_key(const std::string& key) {
  std::string best;
  std::size_t d = std::string::npos;
  for (const Field& f : fields()) {
    const std::size_t e = edit_distance(key, f.doc.key);
    if (e < d) d = e, best = f.doc.key;
  }
  return best;
}

// Whether some key lies under `prefix` (robot, robot.friction, terrain, dynamics).
bool group_of_keys(const std::string& prefix) {
  return std::any_of(fields().begin(), fields().end(), [&](const Field& f) {
    return f.doc.key.size() > prefix.size() && f.doc.key.compare(0, prefix.size(), prefix) == 0 &&
           f.doc.key[prefix.size()] == '.';
  });
}

// Flattens nested maps into dotted keys; sequences, scalars and maps under a key that holds no
// keys are values. load_yaml has checked that a map's keys are distinct words; a key spelled twice
// (robot.mass and robot: {mass}) is refused here.
void flatten(const YAML::Node& node, const std::string& prefix, const std::string& source,
             std::map<std::string, Given>& out) {
  for (const auto& kv : node) {
    const std::string key = prefix.empty() ? kv.first.Scalar() : prefix + "." + kv.first.Scalar();
    const int line = kv.first.Mark().line + 1;
    if (kv.second.IsMap() && group_of_keys(key)) {
      flatten(kv.second, key, source, out);
      continue;
    }
    const auto [first, fresh] = out.try_emplace(key, Given{kv.second, source, line, {}});
    if (!fresh)
      throw InputError(source, line, key,
                       fmt::format("is given twice (first on line {})", first->second.line));
  }
}

}  // namespace

Scenario load_scenario(const std::optional<std::filesystem::path>& file,
                       const std::vector<std::string>& overrides) {
  if (file) {
    std::string text;
    try {
      text = read_input_file(*file, limits::kYamlBytes);
    } catch (const UnreadableFile& e) {
      throw InputError(file->string(), 0, "file", fmt::format("cannot be read: {}", e.what()));
    }
    return load_scenario_text(text, file->string(), file->parent_path(), overrides);
  }
  return load_scenario_text("", "built-in default", {}, overrides);
}

namespace {

// The text's keys, flattened, each with where it was given.
std::map<std::string, Given> parse(const std::string& text, const std::string& source) {
  std::map<std::string, Given> given;
  YAML::Node root = load_yaml(text, source);
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap())
    throw InputError(source, 1, "file", "must be a YAML map of keys (gravity, robot, terrain)");
  flatten(root, "", source, given);
  return given;
}

Scenario build(std::map<std::string, Given> given, const std::string& source,
               const std::filesystem::path& directory, const std::vector<std::string>& overrides) {
  Scenario sc;
  sc.source = source;
  sc.directory = directory;
  for (const std::string& o : overrides) {
    const std::string src = "--set " + excerpt(o);
    const auto eq = o.find('=');
    if (eq == std::string::npos || eq == 0) throw InputError(src, 0, o, "must be KEY=VALUE");
    YAML::Node value;
    try {
      value = load_yaml(o.substr(eq + 1), src);
    } catch (const InputError& e) {
      throw InputError(src, 0, o.substr(0, eq), "the value is not valid YAML: " + e.rule());
    }
    // Replaced, not assigned: assigning a YAML::Node writes through to the node it refers to,
    // which a ScenarioSource's every load shares.
    given.erase(o.substr(0, eq));
    given.emplace(o.substr(0, eq), Given{value, src, 0, {}});
  }
  // KEY[0] / KEY[1]: one foot's value of a per-foot pair, applied after the pairs themselves.
  std::vector<std::tuple<const Field*, int, Given>> elements;
  for (auto it = given.begin(); it != given.end();) {
    const std::string& key = it->first;
    const auto& fs = fields();
    const auto found =
        std::find_if(fs.begin(), fs.end(), [&](const Field& f) { return f.doc.key == key; });
    if (found != fs.end()) {
      ++it;
      continue;
    }
    const bool indexed = key.size() > 3 && key[key.size() - 3] == '[' && key.back() == ']' &&
                         (key[key.size() - 2] == '0' || key[key.size() - 2] == '1');
    const std::string base = indexed ? key.substr(0, key.size() - 3) : key;
    const auto pf = std::find_if(fs.begin(), fs.end(),
                                 [&](const Field& f) { return f.doc.key == base && f.set_foot; });
    if (const std::string rule = detail::pair_index_rule(key); !indexed && !rule.empty())
      throw InputError(it->second.source, it->second.line, key, rule);
    if (!indexed || pf == fs.end())
      throw InputError(
          it->second.source, it->second.line, key,
          fmt::format("unknown key; did you mean '{}'?", nearest_key(base.substr(0, 256))));
    elements.emplace_back(&*pf, key[key.size() - 2] - '0', it->second);
    it = given.erase(it);
  }
  const auto pairs_given = [&](const char* a, const char* b) {
    if (given.count(a) && given.count(b)) {
      const Given& g = given.at(b);
      throw InputError(g.source, g.line, b, fmt::format("give either {} or {}, not both", a, b));
    }
  };
  pairs_given("terrain.angle_deg", "terrain.angle");
  pairs_given("terrain.phase_deg", "terrain.phase");
  pairs_given("terrain.points", "terrain.file");

  std::string type = "slope";
  if (auto it = given.find("terrain.type"); it != given.end()) {
    const Reader r{it->first, it->second, sc.directory};
    type = r.text();
    sc.model.terrain = terrain_of(r);
  }
  CsvOrigin csv;
  for (const Field& f : fields()) {
    const auto it = given.find(f.doc.key);
    if (it == given.end()) continue;
    const Reader r{it->first, it->second, sc.directory, &csv};
    if (!f.types.empty() && std::find(f.types.begin(), f.types.end(), type) == f.types.end())
      r.fail(
          fmt::format("does not apply to terrain type {}; it applies to {}", type, f.doc.applies));
    f.apply(sc.model, r);
  }
  for (const auto& [field, index, g] : elements) {
    const std::string key = fmt::format("{}[{}]", field->doc.key, index);
    const Reader r{key, g, sc.directory};
    field->set_foot(sc.model, index, r.number());
    given[key] = g;
  }
  for (auto [key, target] : {std::pair{"dynamics.rtol", &sc.dynamics.rtol},
                             std::pair{"dynamics.atol", &sc.dynamics.atol},
                             std::pair{"dynamics.max_step", &sc.dynamics.max_step}}) {
    if (auto it = given.find(key); it != given.end()) {
      const Reader r{it->first, it->second, sc.directory};
      *target = r.number();
      try {
        sc.dynamics.validate();
      } catch (const SpecError& e) {
        r.fail(e.rule());
      }
    }
  }
  for (auto [key, target] :
       {std::pair{"dynamics.t_end", &sc.t_end}, std::pair{"dynamics.v0", &sc.v0}}) {
    if (auto it = given.find(key); it != given.end()) {
      const Reader r{it->first, it->second, sc.directory};
      *target = r.number();
      try {
        validate_simulation(0, sc.v0, sc.t_end, 0, sc.dynamics);
      } catch (const SpecError& e) {
        r.fail(e.rule());
      }
    }
  }
  if (auto it = given.find("q"); it != given.end()) {
    const Reader r{it->first, it->second, sc.directory};
    sc.q = r.number();
    if (!std::isfinite(sc.q)) r.fail("must be a finite number");
  }
  // The library's own validation, reported against the key where the user wrote it.
  try {
    (void)compile(sc.model);
  } catch (const SpecError& e) {
    std::string key = given.count(e.field()) ? e.field() : e.field().substr(0, e.field().find('['));
    if (key == "terrain.angle" && !given.count(key)) key = "terrain.angle_deg";
    if (key == "terrain.phase" && !given.count(key)) key = "terrain.phase_deg";
    if (key.rfind("terrain.points", 0) == 0 && given.count("terrain.file")) key = "terrain.file";
    const auto it = given.find(key);
    const std::string rule = detail::compile_rule(
        e, key, it != given.end() && it->second.node.IsScalar() ? it->second.node.Scalar() : "");
    // A point read from the CSV file: reported at its own line there.
    if (key == "terrain.file" && !csv.lines.empty()) {
      std::size_t i = 0;
      if (std::sscanf(e.field().c_str(), "terrain.points[%zu]", &i) == 1 && i < csv.lines.size())
        throw InputError(csv.path, csv.lines[i], key, rule);
      throw InputError(csv.path, 0, key, rule);
    }
    if (it == given.end()) throw InputError(sc.source, 0, key, rule);
    throw InputError(it->second.source, it->second.line, key, rule);
  }
  return sc;
}

}  // namespace

Scenario load_scenario_text(const std::string& text, const std::string& source,
                            const std::filesystem::path& directory,
                            const std::vector<std::string>& overrides) {
  return build(parse(text, source), source, directory, overrides);
}

struct ScenarioSource::Parsed {
  std::map<std::string, Given> given;
  std::string source;
  std::filesystem::path directory;
};

ScenarioSource::ScenarioSource(const std::string& text, const std::string& source,
                               const std::filesystem::path& directory) {
  auto p = std::make_shared<Parsed>(Parsed{parse(text, source), source, directory});
  // The long values are read now; one that does not read is left to fail, as it would, in load.
  for (const char* key : {"terrain.points", "terrain.file"}) {
    const auto it = p->given.find(key);
    if (it == p->given.end()) continue;
    const Reader r{it->first, it->second, p->directory};
    try {
      it->second.points = std::make_shared<const std::vector<Vec2>>(
          it->first == "terrain.file" ? r.csv_points() : r.pairs(""));
    } catch (const InputError&) {
    }
  }
  parsed_ = std::move(p);
}

Scenario ScenarioSource::load(const std::vector<std::string>& overrides) const {
  return build(parsed_->given, parsed_->source, parsed_->directory, overrides);
}

const std::string& ScenarioSource::source() const { return parsed_->source; }

namespace detail {

bool apply_field(ModelSpec& spec, const std::string& key, int index, const std::string& text,
                 const std::string& source) {
  const auto& fs = fields();
  const auto f = std::find_if(fs.begin(), fs.end(), [&](const Field& x) {
    return x.doc.key == key && (index < 0 || x.set_foot);
  });
  if (f == fs.end()) return false;
  const Given g{YAML::Node(text), source, 0, {}};
  const std::filesystem::path here;
  if (index >= 0) {
    const std::string element = fmt::format("{}[{}]", key, index);
    f->set_foot(spec, index, Reader{element, g, here}.number());
    return true;
  }
  const Reader r{key, g, here};
  if (key == "terrain.type") {
    spec.terrain = terrain_of(r);
    return true;
  }
  const std::string type(to_string(static_cast<TerrainKind>(spec.terrain.index())));
  if (!f->types.empty() && std::find(f->types.begin(), f->types.end(), type) == f->types.end())
    r.fail(
        fmt::format("does not apply to terrain type {}; it applies to {}", type, f->doc.applies));
  f->apply(spec, r);
  return true;
}

std::string nearest_field(const std::string& key) { return nearest_key(key); }

std::string pair_index_rule(const std::string& key) {
  const auto open = key.find('[');
  if (open == std::string::npos || key.back() != ']') return {};
  const std::string stem = key.substr(0, open);
  const auto& fs = fields();
  if (std::none_of(fs.begin(), fs.end(),
                   [&](const Field& f) { return f.doc.key == stem && f.set_foot; }))
    return {};
  return fmt::format("the index must be 0 (foot A) or 1 (foot B): {} is a pair", stem);
}

std::string compile_rule(const SpecError& e, const std::string& at, const std::string& given) {
  if (e.field() == "terrain.angle" && !given.empty()) {
    if (at == "terrain.angle_deg") return fmt::format("{} = {}°: {}", at, excerpt(given), e.rule());
    if (const double v = std::strtod(e.value().c_str(), nullptr); std::isfinite(v))
      return fmt::format(
          "{} = {}: {} (terrain.angle is in radians: {} rad is {}°; terrain.angle_deg takes "
          "degrees)",
          e.field(), e.value(), e.rule(), e.value(), numeric::general(v / kDeg, 6));
  }
  return fmt::format("{} = {}: {}", e.field(), e.value(), e.rule());
}

}  // namespace detail

const std::vector<FieldDoc>& scenario_fields() {
  static const std::vector<FieldDoc> docs = [] {
    std::vector<FieldDoc> d;
    for (const Field& f : fields()) d.push_back(f.doc);
    return d;
  }();
  return docs;
}

std::string scenario_reference_markdown() {
  std::string s =
      "# Scenario files\n\n"
      "A scenario is a YAML file in SI units; keys ending in `_deg` take degrees. Every key is "
      "optional:\n"
      "a missing key takes the default below, and with no file at all the built-in default is "
      "used.\n"
      "`--set KEY=VALUE` overrides any key by its dotted path, VALUE in YAML syntax\n"
      "(`--set robot.leg_lengths=[0.1,0.15]`, `--set terrain.type=sinusoid`).\n"
      "Relative paths (`terrain.file`) are resolved from the scenario file's folder.\n\n"
      "This page is generated from the list of fields the parser uses (`footing "
      "scenario-keys`).\n\n"
      "| key | type | unit | default | terrain types | meaning |\n| --- | --- | --- | --- | --- | "
      "--- |\n";
  for (const FieldDoc& f : scenario_fields())
    s += fmt::format("| `{}` | {} | {} | {} | {} | {} |\n", f.key, f.type, f.unit, f.fallback,
                     f.applies.empty() ? "all" : f.applies, f.doc);
  s += "\nA `pair` is one number for both feet or `[foot A, foot B]`; `KEY[0]` or `KEY[1]` sets "
       "one foot's\n"
       "value alone (`--set robot.leg_lengths[1]=0.15`, `--vary robot.leg_lengths[1]=0.1:0.2:11`); "
       "`points` is `[[x, y], ...]`;\n"
       "`discs` is `[[centre, radius], ...]`. A polyline's CSV file has one `x, y` per line, "
       "the cells\n"
       "separated by a comma, a semicolon or spaces and tabs; blank lines and lines starting "
       "with `#` are\n"
       "skipped, and one header of two names (`x, y`) may come before the first point. An "
       "empty cell, a\n"
       "third column or a cell that is not a number is refused at its line "
       "([cli.md](cli.md#limits)).\n";
  return s;
}

}  // namespace footing
