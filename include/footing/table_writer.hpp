// Sweeps and maps as files: sinks that turn blocks into CSV, NumPy .npy or JSON text.
#pragma once

#include <functional>
#include <string>

#include "footing/sweep.hpp"

namespace footing {

enum class TableFormat { csv, npy, json };

/// Where a writer's bytes go, in order (a file, a socket, a string).
using ByteSink = std::function<void(const std::string&)>;

/// A sweep as CSV (header line, one line per row), .npy (format 1.0: the header counts the whole
/// sweep's rows, then one record per row) or JSON (an array of pose documents; needs a sweep
/// that keeps its analyses). Shard 1 writes the header or the opening bracket and shard N the
/// closing one, so the shards' outputs concatenate to the whole sweep's.
class SweepWriter final : public SweepSink {
 public:
  SweepWriter(TableFormat format, const Model& model, SweepColumns columns, ByteSink out);
  void start(const RunExtent& extent) override;
  void encode(const SweepBlock& block, std::string& bytes) const override;
  void write(const SweepBlock& block, const std::string& bytes) override;
  void finish(const RunExtent& extent) override;

 private:
  TableFormat format_;
  const Model& model_;
  SweepColumns columns_;
  ByteSink out_;
};

/// A map the same way: CSV and .npy with the varied key's column first, JSON objects.
class MapWriter final : public MapSink {
 public:
  MapWriter(TableFormat format, std::string key, ByteSink out);
  void start(const RunExtent& extent) override;
  void encode(const MapBlock& block, std::string& bytes) const override;
  void write(const MapBlock& block, const std::string& bytes) override;
  void finish(const RunExtent& extent) override;

 private:
  TableFormat format_;
  std::string key_;
  ByteSink out_;
};

}  // namespace footing
