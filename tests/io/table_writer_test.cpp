// The writers fed from blocks of numbers and codes: the text and bytes each cell becomes, and
// the header and brackets by shard.
#include "footing/table_writer.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <string>

#include "footing/scenario.hpp"

namespace {

using namespace footing;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Two rows of q, status, body_contact, margin, seed_case, set by hand: a pose with an unbounded
// margin and no pose at all.
struct TwoRows {
  SweepColumns columns = parse_sweep_columns("q,status,body_contact,margin,seed_case");
  SweepLayout layout = sweep_layout(columns);
  SweepBlock block;
  TwoRows() {
    block.first = 0;
    block.rows = 2;
    block.layout = &layout;
    block.numbers = {0.5, kInf, 0.25, kNaN};  // q, margin per row
    block.codes = {static_cast<std::int8_t>(PoseStatus::ok),
                   1,
                   static_cast<std::int8_t>(SeedCase::valley),
                   static_cast<std::int8_t>(PoseStatus::no_pose),
                   -1,
                   -1};
  }
};

TEST(BlockWriters, CsvCellsFromNumbersAndCodes) {
  TwoRows t;
  ASSERT_EQ(t.layout.numbers, 2);
  ASSERT_EQ(t.layout.codes, 3);
  std::string out;
  append_csv_rows(t.block, out);
  EXPECT_EQ(out, "0.5,ok,true,,valley\n0.25,no_pose,,,\n");
}

TEST(BlockWriters, NpyRecordsFromNumbersAndCodes) {
  TwoRows t;
  std::string out;
  append_npy_records(t.block, out);
  // q (8), status (7), body_contact (1), margin (8), seed_case (9): 33 bytes a record.
  ASSERT_EQ(out.size(), 66u);
  double q, margin;
  std::memcpy(&q, out.data(), 8);
  std::memcpy(&margin, out.data() + 16, 8);
  EXPECT_EQ(q, 0.5);
  EXPECT_EQ(margin, kInf);
  EXPECT_EQ(out.substr(8, 7), std::string("ok\0\0\0\0\0", 7));
  EXPECT_EQ(out[15], '\x01');
  EXPECT_EQ(out.substr(24, 9), std::string("valley\0\0\0", 9));
  EXPECT_EQ(out.substr(33 + 8, 7), "no_pose");
  EXPECT_EQ(out[33 + 15], '\0');
  EXPECT_EQ(out.substr(33 + 24, 9), std::string(9, '\0'));
}

TEST(BlockWriters, HeadersAndBracketsGoToTheFirstAndLastShard) {
  const Model model = compile(load_scenario(std::nullopt).model);
  TwoRows t;
  for (const auto format : {TableFormat::csv, TableFormat::npy}) {
    std::string first, middle;
    SweepWriter a(format, model, t.columns, [&](const std::string& s) { first += s; });
    SweepWriter b(format, model, t.columns, [&](const std::string& s) { middle += s; });
    a.start({10, 0, 5, {1, 2}});
    b.start({10, 5, 10, {2, 2}});
    b.finish({10, 5, 10, {2, 2}});
    EXPECT_EQ(first,
              format == TableFormat::csv ? csv_header(t.columns) : npy_header(t.columns, 10));
    EXPECT_EQ(middle, "");
  }
  // JSON: the whole sweep's array is "[\n" + rows joined by ",\n" + "\n]\n" across shards.
  Workspace ws;
  SweepBlock rows = t.block;
  rows.analyses = {analyze(model, ws, 0.0), analyze(model, ws, 0.1)};
  std::string whole;
  for (long k = 1; k <= 2; ++k) {
    SweepWriter w(TableFormat::json, model, {}, [&](const std::string& s) { whole += s; });
    const RunExtent e{4, 2 * (k - 1), 2 * k, {k, 2}};
    w.start(e);
    rows.first = e.begin;
    std::string bytes;
    w.encode(rows, bytes);
    w.write(rows, bytes);
    w.finish(e);
  }
  const std::string a = to_json(model, rows.analyses[0]).dump(),
                    b = to_json(model, rows.analyses[1]).dump();
  EXPECT_EQ(whole, "[\n" + a + ",\n" + b + ",\n" + a + ",\n" + b + "\n]\n");
  EXPECT_EQ(nlohmann::json::parse(whole).size(), 4u);
}

}  // namespace
