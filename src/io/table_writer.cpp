// The sweep and map writers: a block's rows as text on the computing threads, the header and the
// closing bracket by shard.
#include "footing/table_writer.hpp"

namespace footing {
namespace {

// JSON's array around the shards' rows: "[" before shard 1's, "]" after shard N's.
std::string json_start(const RunExtent& e) { return e.shard.first() ? "[\n" : ""; }
void json_finish(const RunExtent& e, const ByteSink& out) {
  if (e.shard.last()) out("\n]\n");
}

}  // namespace

SweepWriter::SweepWriter(TableFormat format, const Model& model, SweepColumns columns, ByteSink out)
    : format_(format), model_(model), columns_(std::move(columns)), out_(std::move(out)) {}

void SweepWriter::start(const RunExtent& e) {
  if (!e.shard.first()) return;
  out_(format_ == TableFormat::json  ? json_start(e)
       : format_ == TableFormat::npy ? npy_header(columns_, e.total)
                                     : csv_header(columns_));
}

void SweepWriter::encode(const SweepBlock& b, std::string& bytes) const {
  switch (format_) {
    case TableFormat::csv:
      return append_csv_rows(b, bytes);
    case TableFormat::npy:
      return append_npy_records(b, bytes);
    case TableFormat::json:
      return append_json_rows(model_, b, bytes);
  }
}

void SweepWriter::write(const SweepBlock&, const std::string& bytes) { out_(bytes); }

void SweepWriter::finish(const RunExtent& e) {
  if (format_ == TableFormat::json) json_finish(e, out_);
}

MapWriter::MapWriter(TableFormat format, std::string key, ByteSink out)
    : format_(format), key_(std::move(key)), out_(std::move(out)) {}

void MapWriter::start(const RunExtent& e) {
  if (!e.shard.first()) return;
  out_(format_ == TableFormat::json  ? json_start(e)
       : format_ == TableFormat::npy ? map_npy_header(key_, e.total)
                                     : map_csv_header(key_));
}

void MapWriter::encode(const MapBlock& b, std::string& bytes) const {
  for (std::size_t r = 0; r < b.points.size(); ++r) switch (format_) {
      case TableFormat::csv:
        append_map_csv_row(b.points[r], bytes);
        break;
      case TableFormat::npy:
        append_map_npy_record(b.points[r], bytes);
        break;
      case TableFormat::json:
        if (b.first + static_cast<long>(r) > 0) bytes += ",\n";
        bytes += to_json(b.points[r]).dump();
        break;
    }
}

void MapWriter::write(const MapBlock&, const std::string& bytes) { out_(bytes); }

void MapWriter::finish(const RunExtent& e) {
  if (format_ == TableFormat::json) json_finish(e, out_);
}

}  // namespace footing
