// The footing binary end to end: every example, and each kind of bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct Outcome {
  int code = -1;
  std::string out, err;
};

Outcome run(const std::string& args) {
  const fs::path err_file =
      fs::temp_directory_path() / ("footing_cli_err_" + std::to_string(::getpid()));
  const std::string cmd =
      std::string(FOOTING_BINARY_DIR) + "/footing " + args + " 2>" + err_file.string();
  Outcome r;
  FILE* p = ::popen(cmd.c_str(), "r");
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = ::pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream e(err_file);
  r.err.assign(std::istreambuf_iterator<char>(e), {});
  fs::remove(err_file);
  return r;
}

std::string example(const std::string& name) {
  return std::string(FOOTING_SOURCE_DIR) + "/examples/" + name;
}

fs::path temp_file(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / name;
  std::ofstream(p) << text;
  return p;
}

TEST(Cli, EveryExampleGivesAPose) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(std::string(FOOTING_SOURCE_DIR) + "/examples")) {
    if (entry.path().extension() != ".yaml") continue;
    ++count;
    const Outcome r = run("pose " + entry.path().string() + " --format json");
    SCOPED_TRACE(entry.path().string() + "\n" + r.err);
    ASSERT_EQ(r.code, 0);
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["status"], "ok");
    EXPECT_EQ(j["contacts"].size(), 2u);
  }
  EXPECT_GE(count, 11);
}

TEST(Cli, SeedCasesOfTheZigzagExamples) {
  for (const std::string c : {"same_face", "valley", "ridge", "face_gap", "gap_gap"}) {
    const Outcome r = run("pose " + example("zigzag_" + c + ".yaml") + " --format json");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out)["seed_case"], c);
  }
}

TEST(Cli, CylinderCase2IsALegSide) {
  const Outcome r = run("pose " + example("cylinders_case2.yaml") + " --format json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["contacts"][1]["feature"], "B_leg");
}

TEST(Cli, DefaultScenarioPrintsATable) {
  const Outcome r = run("pose");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("pitch"), std::string::npos);
  EXPECT_NE(r.out.find("B_tip"), std::string::npos);
}

TEST(Cli, NoPoseIsAnAnswer) {
  const Outcome r = run("pose --set terrain.type=polyline --q 5 --format json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["status"], "no_pose");
}

TEST(Cli, HelpAndVersion) {
  EXPECT_EQ(run("--help").code, 0);
  EXPECT_EQ(run("pose --help").code, 0);
  EXPECT_EQ(run("scenario-keys --help").code, 0);
  const Outcome v = run("--version");
  EXPECT_EQ(v.code, 0);
  EXPECT_FALSE(v.out.empty());
}

struct BadCase {
  std::string args, must_mention;
};

TEST(Cli, BadInputExitsTwoAndNamesTheProblem) {
  const fs::path unknown = temp_file("footing_unknown.yaml", "robot:\n  spine_lenght: 0.3\n");
  const fs::path wrong_type = temp_file("footing_type.yaml", "robot:\n  mass: heavy\n");
  const fs::path out_of_range = temp_file("footing_range.yaml", "\nrobot:\n  mass: -1\n");
  const fs::path malformed = temp_file("footing_malformed.yaml", "robot: [1, 2\n");
  const fs::path bad_csv_yaml =
      temp_file("footing_csv.yaml", "terrain:\n  type: polyline\n  file: footing_bad.csv\n");
  temp_file("footing_bad.csv", "x,y\n0,0\n1,zero\n");
  const BadCase cases[] = {
      {"pose " + unknown.string(), "spine_length"},  // nearest key suggested
      {"pose " + wrong_type.string(), "robot.mass"},
      {"pose " + out_of_range.string(), ":3: robot.mass"},  // file, line and key
      {"pose " + malformed.string(), "footing_malformed.yaml"},
      {"pose " + bad_csv_yaml.string(), "footing_bad.csv:3"},
      {"pose /nonexistent/scenario.yaml", "cannot be read"},
      {"pose --set robot.leg_lengths=[0.1]", "robot.leg_lengths"},
      {"pose --set robot.leg_lengths=[0.1,5]", "limits"},
      {"pose --set terrain.type=moon", "unknown terrain type"},
      {"pose --set terrain.radius=0.1", "does not apply"},
      {"pose --set robot.friction.kinetic=0.9", "kinetic"},
      {"pose --set gravity=.nan", "gravity"},
      {"pose --q abc", "q"},
      {"pose --format xml", "format"},
      {"sweep --q 0:1:0 --out " + (fs::temp_directory_path() / "footing_bad_sweep.csv").string(),
       "COUNT"},
      {"sweep --q 0:1 --out " + (fs::temp_directory_path() / "footing_bad_sweep.csv").string(),
       "FROM:TO:COUNT"},
      {"sweep --q 0:1:5 --out " + (fs::temp_directory_path() / "footing_bad_sweep.txt").string(),
       ".csv, .npy or .json"},
      {"sweep --q 0:1:5 --shard 3/2 --out " +
           (fs::temp_directory_path() / "footing_bad_sweep.csv").string(),
       "K <= N"},
      {"sweep --q 0:1:5 --set robot.mass=0 --out " +
           (fs::temp_directory_path() / "footing_bad_sweep.csv").string(),
       "robot.mass"},
      {"sweep --q 0:1:5 --columns q,pich --out " +
           (fs::temp_directory_path() / "footing_bad_sweep.csv").string(),
       "no column 'pich'"},
      {"sweep --q 0:1:5 --columns q --out " +
           (fs::temp_directory_path() / "footing_bad_sweep.json").string(),
       "CSV and .npy output only"},
      {"sweep --q 0:1:5 --columns q,pitch,q --out " +
           (fs::temp_directory_path() / "footing_bad_sweep.npy").string(),
       "names a column twice"},
      {"map --q 0:1:5 --vary robot.mass=1:2:2 --out " +
           (fs::temp_directory_path() / "footing_bad_map.txt").string(),
       ".csv, .npy, .json or .svg"},
      {"map --q 0:1:5 --vary robot.mass --out " +
           (fs::temp_directory_path() / "footing_bad_map.csv").string(),
       "KEY=FROM:TO:M"},
      {"draw --out " + (fs::temp_directory_path() / "footing_bad.png").string(), ".svg"},
      {"frobnicate", "subcommand"},
  };
  for (const BadCase& c : cases) {
    const Outcome r = run(c.args);
    SCOPED_TRACE(c.args);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_NE(r.err.find(c.must_mention), std::string::npos) << r.err;
  }
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(Cli, FailedRunsLeaveNoOutputFile) {
  const fs::path out = fs::temp_directory_path() / "footing_never_written.csv";
  fs::remove(out);
  EXPECT_EQ(run("sweep --q 0:1:5 --set robot.mass=-1 --out " + out.string()).code, 2);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(out.string() + ".partial"));
}

TEST(Cli, SweepCsvHasOneRowPerQ) {
  const fs::path out = fs::temp_directory_path() / "footing_sweep.csv";
  const Outcome r =
      run("sweep " + example("sinusoid.yaml") + " --q 0:0.4:41 --quiet --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(out);
  std::string line;
  int rows = -1;
  std::getline(in, line);
  const auto columns = std::count(line.begin(), line.end(), ',') + 1;
  EXPECT_EQ(line.rfind("q,status,pitch", 0), 0u);
  while (std::getline(in, line)) {
    ++rows;
    EXPECT_EQ(std::count(line.begin(), line.end(), ',') + 1, columns) << line;
    EXPECT_EQ(line.find(",ok,"), line.find(',')) << line;
  }
  EXPECT_EQ(rows + 1, 41);
}

TEST(Cli, SweepIsIdenticalForAnyThreadCountAndShardsConcatenate) {
  const fs::path dir = fs::temp_directory_path();
  const std::string base = "sweep " + example("zigzag_ridge.yaml") + " --q -0.1:0.3:1001 --quiet ";
  for (const std::string ext : {".csv", ".npy", ".json"}) {
    const fs::path one = dir / ("footing_t1" + ext), two = dir / ("footing_t2" + ext);
    ASSERT_EQ(run(base + "--threads 1 --out " + one.string()).code, 0);
    ASSERT_EQ(run(base + "--threads 2 --out " + two.string()).code, 0);
    const std::string whole = slurp(one);
    EXPECT_EQ(whole, slurp(two)) << ext;
    std::string joined;
    for (int k = 1; k <= 3; ++k) {
      const fs::path part = dir / ("footing_shard" + std::to_string(k) + ext);
      ASSERT_EQ(
          run(base + "--threads 2 --shard " + std::to_string(k) + "/3 --out " + part.string()).code,
          0);
      joined += slurp(part);
    }
    EXPECT_EQ(joined, whole) << ext;
    if (ext == ".json") {
      EXPECT_EQ(nlohmann::json::parse(whole).size(), 1001u);
    }
  }
}

// The cells of one CSV line.
std::vector<std::string> cells_of(const std::string& line) {
  std::vector<std::string> cells(1);
  for (char c : line) {
    if (c == ',')
      cells.emplace_back();
    else
      cells.back() += c;
  }
  return cells;
}

// --columns picks cells out of the full rows: the same cells, in the order asked for.
TEST(Cli, SweepColumnsAreTheFullRowsCells) {
  const fs::path dir = fs::temp_directory_path();
  const fs::path full = dir / "footing_cols_full.csv", some = dir / "footing_cols_some.csv";
  // A range that leaves the polyline, so that no-pose rows are picked from too.
  const std::string base = "sweep " + example("step.yaml") + " --q -2:2:201 --quiet ";
  ASSERT_EQ(run(base + "--out " + full.string()).code, 0);
  const std::vector<std::string> asked = {"mu_star_A", "q", "contact_B_feature", "tilt_up",
                                          "status"};
  ASSERT_EQ(
      run(base + "--columns mu_star_A,q,contact_B_feature,tilt_up,status --out " + some.string())
          .code,
      0);
  std::ifstream a(full), b(some);
  std::string la, lb;
  std::getline(a, la);
  const std::vector<std::string> header = cells_of(la);
  std::vector<std::size_t> at;
  for (const std::string& name : asked)
    at.push_back(std::find(header.begin(), header.end(), name) - header.begin());
  std::getline(b, lb);
  EXPECT_EQ(lb, "mu_star_A,q,contact_B_feature,tilt_up,status");
  int rows = 0, no_pose = 0;
  while (std::getline(a, la)) {
    ASSERT_TRUE(std::getline(b, lb));
    const auto full_cells = cells_of(la), picked = cells_of(lb);
    ASSERT_EQ(picked.size(), asked.size()) << lb;
    for (std::size_t k = 0; k < asked.size(); ++k)
      EXPECT_EQ(picked[k], full_cells[at[k]]) << asked[k] << ": " << la;
    no_pose += full_cells[1] == "no_pose";
    ++rows;
  }
  EXPECT_FALSE(std::getline(b, lb));
  EXPECT_EQ(rows, 201);
  EXPECT_GT(no_pose, 0);
}

// A .npy file read by hand (NumPy's format 1.0): its header, fields and records.
struct NpyFile {
  struct Field {
    std::string name, type;
    std::size_t offset = 0, size = 0;
  };
  std::vector<Field> fields;
  std::size_t record = 0, rows = 0, data = 0;
  std::string bytes;
};

NpyFile read_npy(const fs::path& path) {
  NpyFile f;
  f.bytes = slurp(path);
  EXPECT_EQ(f.bytes.substr(0, 8), std::string("\x93NUMPY\x01\x00", 8));
  const std::size_t length =
      static_cast<unsigned char>(f.bytes[8]) + 256u * static_cast<unsigned char>(f.bytes[9]);
  f.data = 10 + length;
  EXPECT_EQ(f.data % 64, 0u);
  const std::string header = f.bytes.substr(10, length);
  EXPECT_EQ(header.back(), '\n');
  EXPECT_NE(header.find("'fortran_order': False"), std::string::npos) << header;
  const std::size_t shape = header.find("'shape': (");
  EXPECT_NE(shape, std::string::npos) << header;
  f.rows = std::stoul(header.substr(shape + 10));
  // descr: a list of ('name', 'type') pairs.
  for (std::size_t at = header.find("('"); at != std::string::npos;
       at = header.find("('", at + 1)) {
    const std::size_t name_end = header.find("', '", at), type_end = header.find("')", name_end);
    NpyFile::Field field{header.substr(at + 2, name_end - at - 2),
                         header.substr(name_end + 4, type_end - name_end - 4)};
    field.size = field.type == "<f8"   ? 8
                 : field.type == "|b1" ? 1
                                       : std::stoul(field.type.substr(2));
    EXPECT_TRUE(field.type == "<f8" || field.type == "|b1" || field.type.rfind("|S", 0) == 0)
        << field.type;
    field.offset = f.record;
    f.record += field.size;
    f.fields.push_back(field);
  }
  return f;
}

// The .npy file holds the CSV file's cells: the same doubles (bit for bit) where the cell has a
// number, a non-finite double where it is empty, the same words and flags. Returns how many
// numbers were empty cells.
std::size_t expect_npy_holds_csv(const fs::path& npy, const fs::path& csv) {
  const NpyFile f = read_npy(npy);
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = cells_of(line);
  EXPECT_EQ(f.fields.size(), header.size());
  if (f.fields.size() != header.size()) return 0;
  for (std::size_t k = 0; k < header.size(); ++k) EXPECT_EQ(f.fields[k].name, header[k]);
  EXPECT_EQ(f.bytes.size(), f.data + f.rows * f.record);
  std::size_t row = 0, empty_numbers = 0;
  while (std::getline(in, line) && row < f.rows) {
    const std::vector<std::string> cells = cells_of(line);
    const char* rec = f.bytes.data() + f.data + row * f.record;
    for (std::size_t k = 0; k < cells.size(); ++k) {
      const NpyFile::Field& field = f.fields[k];
      const std::string& cell = cells[k];
      SCOPED_TRACE(field.name + " in " + line);
      if (field.type == "<f8") {
        double v;
        std::memcpy(&v, rec + field.offset, 8);
        if (cell.empty()) {
          EXPECT_FALSE(std::isfinite(v));
          ++empty_numbers;
        } else {
          EXPECT_EQ(std::bit_cast<std::uint64_t>(v), std::bit_cast<std::uint64_t>(std::stod(cell)));
        }
      } else if (field.type == "|b1") {
        EXPECT_EQ(rec[field.offset], cell == "true" ? 1 : 0);
      } else {
        const std::string word(rec + field.offset, field.size);
        EXPECT_EQ(word.substr(0, word.find('\0')), cell);
        EXPECT_EQ(word.find_first_not_of('\0', cell.size()), std::string::npos);
      }
    }
    ++row;
  }
  EXPECT_EQ(row, f.rows);
  EXPECT_FALSE(std::getline(in, line)) << "more CSV rows than .npy records";
  return empty_numbers;
}

TEST(Cli, SweepNpyHoldsTheCsvCells) {
  const fs::path dir = fs::temp_directory_path();
  // The step leaves the polyline (no-pose rows); the cylinders give body contacts and open
  // support intervals.
  for (const std::string& args :
       {"sweep " + example("step.yaml") + " --q -2:2:201",
        "sweep " + example("cylinders_case2.yaml") + " --q -0.3:0.5:301",
        "sweep " + example("step.yaml") + " --q -2:2:51 --columns feasible,q,seed_case,margin"}) {
    SCOPED_TRACE(args);
    const fs::path csv = dir / "footing_npy_check.csv", npy = dir / "footing_npy_check.npy";
    ASSERT_EQ(run(args + " --quiet --out " + csv.string()).code, 0);
    ASSERT_EQ(run(args + " --quiet --out " + npy.string()).code, 0);
    EXPECT_GT(expect_npy_holds_csv(npy, csv), 0u);
  }
}

TEST(Cli, MapNpyHoldsTheCsvCellsAndItsShardsConcatenate) {
  const fs::path dir = fs::temp_directory_path();
  const std::string base = "map " + example("step.yaml") +
                           " --q -2:2:41 --vary robot.leg_lengths[1]=0.05:0.2:5 --quiet ";
  const fs::path csv = dir / "footing_map_check.csv", npy = dir / "footing_map_check.npy";
  ASSERT_EQ(run(base + "--out " + csv.string()).code, 0);
  ASSERT_EQ(run(base + "--threads 2 --out " + npy.string()).code, 0);
  EXPECT_GT(expect_npy_holds_csv(npy, csv), 0u);
  std::string joined;
  for (int k = 1; k <= 3; ++k) {
    const fs::path part = dir / ("footing_map_shard" + std::to_string(k) + ".npy");
    ASSERT_EQ(run(base + "--shard " + std::to_string(k) + "/3 --out " + part.string()).code, 0);
    joined += slurp(part);
  }
  EXPECT_EQ(joined, slurp(npy));
}

TEST(Cli, PoseJsonHasTheDocumentedShape) {
  const Outcome r = run("pose " + example("zigzag_valley.yaml") + " --format json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k :
       {"q", "status", "message", "pose", "contacts", "body_contact", "seed_case", "statics"})
    EXPECT_TRUE(j.contains(k)) << k;
  for (const char* k : {"pitch", "com", "hips", "feet"}) EXPECT_TRUE(j["pose"].contains(k)) << k;
  for (const auto& c : j["contacts"])
    for (const char* k : {"feature", "point", "normal", "tangent_angle"})
      EXPECT_TRUE(c.contains(k)) << k;
  const auto& s = j["statics"];
  for (const char* k :
       {"vertical", "mu_star", "lambda_at_mu_star", "mu", "feasible", "lambda_interval",
        "support_interval", "margin", "legs", "dV", "d2V", "critical_tilt"})
    EXPECT_TRUE(s.contains(k)) << k;
  EXPECT_TRUE(s["vertical"].contains("forces"));
  EXPECT_TRUE(s["vertical"].contains("mu_required"));
  EXPECT_EQ(s["legs"].size(), 2u);
  EXPECT_EQ(s["critical_tilt"].size(), 2u);
  // The symmetric-valley story of the seed: the vertical solution needs tan 30°, much more than μ*.
  EXPECT_NEAR(s["vertical"]["mu_required"].get<double>(), std::tan(std::numbers::pi / 6), 1e-9);
  EXPECT_LT(s["mu_star"].get<double>(), 0.1);
  // Per-foot friction is reported as pairs.
  const Outcome pf = run("pose " + example("zigzag_valley.yaml") +
                         " --set robot.friction.static=[0.6,0.8] --format json");
  const auto jp = nlohmann::json::parse(pf.out);
  EXPECT_EQ(jp["statics"]["mu"].size(), 2u);
  EXPECT_EQ(jp["statics"]["mu_star"].size(), 2u);
}

TEST(Cli, MapAndDrawWriteTheirFiles) {
  const fs::path dir = fs::temp_directory_path();
  const fs::path csv = dir / "footing_map.csv", svg = dir / "footing_map.svg",
                 fbd = dir / "footing_fbd.svg";
  ASSERT_EQ(
      run("map " + example("slope_equal_legs.yaml") +
          " --q -0.1:0.1:5 --vary robot.leg_lengths=0.05:0.15:3 --quiet --out " + csv.string())
          .code,
      0);
  std::ifstream in(csv);
  std::string line;
  int rows = 0;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("robot.leg_lengths,q,status,mu_star", 0), 0u);
  while (std::getline(in, line)) {
    ++rows;
    // On a slope with equal legs and G between the feet, μ* = tan θ whatever the leg length.
    const auto fields = line.find(",ok,");
    ASSERT_NE(fields, std::string::npos) << line;
    EXPECT_NEAR(std::stod(line.substr(fields + 4)), std::tan(20 * std::numbers::pi / 180), 1e-12)
        << line;
  }
  EXPECT_EQ(rows, 15);
  ASSERT_EQ(run("map " + example("sinusoid.yaml") +
                " --q 0:0.4:9 --vary terrain.amplitude=0.0:0.03:4 --quiet --out " + svg.string())
                .code,
            0);
  EXPECT_NE(slurp(svg).find("<svg"), std::string::npos);
  ASSERT_EQ(run("draw " + example("cylinders_case2.yaml") + " --out " + fbd.string()).code, 0);
  const std::string d = slurp(fbd);
  EXPECT_NE(d.find("<svg"), std::string::npos);
  EXPECT_NE(d.find("B_leg"), std::string::npos);
}

TEST(Cli, ScenarioDocsAreGeneratedFromTheParsersFieldList) {
  const Outcome r = run("scenario-keys");
  ASSERT_EQ(r.code, 0);
  EXPECT_EQ(r.out, slurp(std::string(FOOTING_SOURCE_DIR) + "/docs/scenario.md"))
      << "regenerate: ./build/release/footing scenario-keys > docs/scenario.md";
  for (const char* key :
       {"robot.spine_length", "robot.friction.static", "terrain.harmonics", "terrain.discs", "q"})
    EXPECT_NE(r.out.find(std::string("`") + key + "`"), std::string::npos) << key;
}

TEST(Cli, OneFootsValueOfAPair) {
  const Outcome r = run("pose --set robot.leg_lengths[1]=0.15 --format json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  // Foot B at distance L_AB = √(Ls² + (L2 − L1)²) from foot A.
  const auto& f = j["pose"]["feet"];
  EXPECT_NEAR(std::hypot(f[1][0].get<double>() - f[0][0].get<double>(),
                         f[1][1].get<double>() - f[0][1].get<double>()),
              std::hypot(0.30, 0.05), 1e-10);
}

TEST(Cli, SimulateJsonHasTheDocumentedShape) {
  const Outcome r = run("simulate " + example("slope_equal_legs.yaml") +
                        " --set robot.friction.static=0.2 --set robot.friction.kinetic=0.1 --t-end "
                        "0.3 --samples-every 0.1 --format json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "completed");
  ASSERT_EQ(j["samples"].size(), 4u);  // t = 0, 0.1, 0.2, 0.3
  for (const auto& s : j["samples"])
    for (const char* k : {"t", "q", "v", "normal_forces", "energy"})
      EXPECT_TRUE(s.contains(k)) << k;
  ASSERT_GE(j["events"].size(), 2u);
  EXPECT_EQ(j["events"].front()["kind"], "slide");
  EXPECT_EQ(j["events"].back()["kind"], "end_time");
  // Downhill from rest: q(t) = ½·q̈·t², q̈ = −g·(sin θ − μ_k cos θ)·cos θ (docs/model.md §7).
  const double th = 20 * std::numbers::pi / 180,
               qdd = -9.81 * (std::sin(th) - 0.1 * std::cos(th)) * std::cos(th);
  EXPECT_NEAR(j["samples"][3]["q"].get<double>(), 0.5 * qdd * 0.09, 1e-9);
  const fs::path csv = fs::temp_directory_path() / "footing_sim.csv";
  ASSERT_EQ(run("simulate --t-end 0.1 --out " + csv.string()).code, 0);
  EXPECT_EQ(slurp(csv).rfind("t,q,v,N_A,N_B,energy,stuck\n", 0), 0u);
}

}  // namespace
