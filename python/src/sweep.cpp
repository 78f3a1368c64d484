// Scenario.sweep and Scenario.map: the library's sweep and map on all cores with the GIL
// released, their cells written straight into NumPy arrays (memory O(result)), interruptible
// by Ctrl-C between blocks.
#include "footing/sweep.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cstring>

#include "bindings.hpp"
#include "footing/output.hpp"

namespace footing::python {

namespace {

// Between blocks, on the calling thread: Ctrl-C (Python's pending signals) and a progress
// callable. A Python error stops the run; it is raised once the run has returned.
struct Poll {
  py::object progress;
  bool failed = false;

  void install(RunOptions& run) {
    run.cancel = [this] {
      py::gil_scoped_acquire gil;
      if (!failed && PyErr_CheckSignals() != 0) failed = true;
      return failed;
    };
    if (!progress.is_none())
      run.progress = [this](long done, long total) {
        py::gil_scoped_acquire gil;
        if (failed) return;
        try {
          progress(done, total);
        } catch (py::error_already_set& e) {
          e.restore();
          failed = true;
        }
      };
  }
  // With the GIL held, after the run.
  void raise_if_failed() const {
    if (failed) throw py::error_already_set();
  }
};

RunOptions run_options(int threads, long block) {
  if (threads < 0) throw std::invalid_argument("threads must be >= 0 (0: every core)");
  if (block < 1) throw std::invalid_argument("block must be >= 1");
  RunOptions run;
  run.threads = threads;
  run.block = block;
  return run;
}

// The sweep's cells into one array per chosen column, each block's rows written on the thread
// that computed them (encode), so the calling thread only orders the blocks.
class ColumnSink final : public SweepSink {
 public:
  std::vector<double*> numbers;     // per number slot: its column's array
  std::vector<std::int8_t*> codes;  // per code slot: its column's array (flags: 0 or 1)
  void encode(const SweepBlock& b, std::string&) const override {
    const SweepLayout& l = *b.layout;
    for (int k = 0; k < l.numbers; ++k) {
      double* out = numbers[static_cast<std::size_t>(k)] + b.first;
      for (long r = 0; r < b.rows; ++r) out[r] = b.number(r, k);
    }
    for (int k = 0; k < l.codes; ++k) {
      std::int8_t* out = codes[static_cast<std::size_t>(k)] + b.first;
      for (long r = 0; r < b.rows; ++r) out[r] = static_cast<std::int8_t>(b.code(r, k));
    }
  }
  void write(const SweepBlock&, const std::string&) override {}
};

// A word column's codes as text: the words of codes 0 … the largest present ("" for −1 is the
// caller's).
py::list word_table(int column, const std::int8_t* codes, long rows) {
  int top = -1;
  for (long r = 0; r < rows; ++r) top = std::max(top, static_cast<int>(codes[r]));
  py::list words;
  for (int c = 0; c <= top; ++c) words.append(py::str(std::string(sweep_word(column, c))));
  return words;
}

// [(name, kind, array, words)] in column order: kind "number" (float64), "flag" (bool), "word"
// (int8 codes, −1 missing, with `words` the text of codes 0, 1, …).
py::list run_sweep(const PyScenario& s, const QValues& q, const std::string& names, int threads,
                   long block, py::object progress) {
  const SweepColumns columns = names.empty() ? SweepColumns{} : parse_sweep_columns(names);
  for (std::size_t k = 0; k < columns.index.size(); ++k)
    if (std::count(columns.index.begin(), columns.index.begin() + static_cast<std::ptrdiff_t>(k),
                   columns.index[k]) > 0)
      throw std::invalid_argument("columns: names a column twice");
  RunOptions run = run_options(threads, block);
  const SweepLayout layout = sweep_layout(columns);
  const long rows = q.size();
  // One array per chosen column, in column order; the sink finds each by its slot in a block.
  ColumnSink sink;
  sink.numbers.resize(static_cast<std::size_t>(layout.numbers));
  sink.codes.resize(static_cast<std::size_t>(layout.codes));
  std::vector<py::array> arrays;
  for (std::size_t k = 0; k < layout.columns.size(); ++k) {
    const auto slot = static_cast<std::size_t>(layout.slot[k]);
    if (sweep_column(layout.columns[k]).kind == CellKind::number) {
      py::array_t<double> a(rows);
      sink.numbers[slot] = a.mutable_data();
      arrays.push_back(std::move(a));
    } else {
      py::array_t<std::int8_t> a(rows);
      sink.codes[slot] = a.mutable_data();
      arrays.push_back(std::move(a));
    }
  }
  Poll poll{std::move(progress)};
  poll.install(run);
  SweepSpec spec;
  spec.q = q;
  spec.columns = columns;
  {
    py::gil_scoped_release release;
    sweep(s.model(), spec, run, sink);
  }
  poll.raise_if_failed();
  py::list out;
  for (std::size_t k = 0; k < layout.columns.size(); ++k) {
    const SweepColumnInfo info = sweep_column(layout.columns[k]);
    py::array& a = arrays[k];
    if (info.kind == CellKind::number) {
      out.append(py::make_tuple(std::string(info.name), "number", a, py::none()));
    } else if (info.kind == CellKind::flag) {
      // 0 or 1, and −1 (missing) reads false, as in the .npy file.
      auto* codes = static_cast<std::int8_t*>(a.mutable_data());
      py::array_t<bool> flags(rows);
      bool* f = flags.mutable_data();
      for (long r = 0; r < rows; ++r) f[r] = codes[r] == 1;
      out.append(py::make_tuple(std::string(info.name), "flag", flags, py::none()));
    } else {
      const auto* codes = static_cast<const std::int8_t*>(a.data());
      out.append(py::make_tuple(std::string(info.name), "word", a,
                                word_table(layout.columns[k], codes, rows)));
    }
  }
  return out;
}

Range range_of(py::tuple t) {
  if (t.size() != 3) throw std::invalid_argument("a range is (from, to, count)");
  return Range{t[0].cast<double>(), t[1].cast<double>(), t[2].cast<long>()};
}

}  // namespace

void bind_sweep(py::module_& m, py::class_<PyScenario>& cls) {
  m.def(
      "_parse_range",
      [](const std::string& text) {
        const Range r = parse_range(text);
        return py::make_tuple(r.from, r.to, r.count);
      },
      "FROM:TO:COUNT as (from, to, count), checked as --q checks it (ValueError: the rule).");
  m.def(
      "_range_values",
      [](double from, double to, long count) {
        const Range r{from, to, count};
        py::array_t<double> a(count);
        double* v = a.mutable_data();
        for (long i = 0; i < count; ++i) v[i] = r.at(i);
        return a;
      },
      "The q of a range, exactly as a sweep over (from, to, count) computes them.");
  m.def(
      "_sweep_columns",
      [] {
        py::list out;
        for (int c = 0; c < sweep_column_count(); ++c) {
          const SweepColumnInfo info = sweep_column(c);
          out.append(py::make_tuple(std::string(info.name), info.kind == CellKind::number ? "number"
                                                            : info.kind == CellKind::flag
                                                                ? "flag"
                                                                : "word"));
        }
        return out;
      },
      "[(name, kind)]: every sweep column in the order of the full row.");
  cls.def(
      "_sweep_range",
      [](const PyScenario& s, double from, double to, long count, const std::string& columns,
         int threads, long block, py::object progress) {
        return run_sweep(s, Range{from, to, count}, columns, threads, block, std::move(progress));
      },
      py::arg("from_"), py::arg("to"), py::arg("count"), py::arg("columns"), py::arg("threads"),
      py::arg("block"), py::arg("progress"));
  cls.def(
      "_sweep_list",
      [](const PyScenario& s, py::array_t<double, py::array::c_style | py::array::forcecast> q,
         const std::string& columns, int threads, long block, py::object progress) {
        if (q.ndim() != 1) throw std::invalid_argument("q must be one-dimensional");
        std::vector<double> list(q.data(), q.data() + q.size());
        return run_sweep(s, QValues(std::move(list)), columns, threads, block, std::move(progress));
      },
      py::arg("q"), py::arg("columns"), py::arg("threads"), py::arg("block"), py::arg("progress"));
  cls.def(
      "_map",
      [](const PyScenario& s, py::tuple q, const std::string& key, py::tuple values, int threads,
         long block, py::object progress) {
        MapSpec spec{.q = range_of(q),
                     .key = key,
                     .values = range_of(values),
                     .analysis = analysis_for_map(),
                     .source = "values"};
        (void)map_points(spec);  // throws std::invalid_argument for a grid beyond kMaxRows
        RunOptions run = run_options(threads, block);
        const auto shape = std::vector<py::ssize_t>{spec.values.count, spec.q.count};
        py::array_t<double> mu_star(shape), margin(shape), vertical(shape);
        py::array_t<bool> feasible(shape), ok(shape);
        struct Grid final : MapSink {
          double *mu_star, *margin, *vertical;
          bool *feasible, *ok;
          void encode(const MapBlock& b, std::string&) const override {
            for (long j = 0; j < b.rows; ++j) {
              const MapPoint& p = b.points[static_cast<std::size_t>(j)];
              const long i = b.first + j;
              mu_star[i] = p.mu_star;
              margin[i] = p.margin;
              vertical[i] = p.vertical_mu_required;
              feasible[i] = p.feasible;
              ok[i] = p.status == PoseStatus::ok;
            }
          }
          void write(const MapBlock&, const std::string&) override {}
        } grid;
        grid.mu_star = mu_star.mutable_data();
        grid.margin = margin.mutable_data();
        grid.vertical = vertical.mutable_data();
        grid.feasible = feasible.mutable_data();
        grid.ok = ok.mutable_data();
        Poll poll{std::move(progress)};
        poll.install(run);
        {
          py::gil_scoped_release release;
          map(s.loaded->scenario.model, spec, run, grid);
        }
        poll.raise_if_failed();
        py::dict out;
        out["mu_star"] = mu_star;
        out["feasible"] = feasible;
        out["margin"] = margin;
        out["vertical_mu_required"] = vertical;
        out["ok"] = ok;
        return out;
      },
      py::arg("q"), py::arg("key"), py::arg("values"), py::arg("threads"), py::arg("block"),
      py::arg("progress"));
}

}  // namespace footing::python
