#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <future>
#include <mutex>
#include <optional>
#include <string>
#include <variant>

#include "bindings.hpp"
#include "footfall/bench/outputs.hpp"
#include "footfall/bench/run_columns.hpp"
#include "footfall/bench/suite.hpp"
#include "footfall/error.hpp"
#include "footfall/io/atomic_file.hpp"

namespace footfall::python {

namespace {

/// A row as Python sees it: runs.csv's columns (the column table), parsed
/// (NaN where empty).
py::dict row_dict(const bench::RunRow& r) {
  py::dict d;
  for (const bench::Column& c : bench::run_columns())
    d[py::str(std::string(c.name))] =
        std::visit([](const auto& v) { return py::cast(v); }, c.get(r));
  return d;
}

struct PyBenchResult {
  bench::SuiteInfo info;
  bench::BenchResult result;
  bench::Shard shard;
  int threads{1};
};

}  // namespace

void define_bench(py::module_& m) {
  py::class_<bench::Suite>(m, "Suite", "A benchmark suite manifest (footfall.suite v1), checked.")
      .def_static("load", &bench::load_suite, py::arg("path"),
                  "Reads a suite; relative paths inside are taken from its folder.")
      .def_static(
          "parse",
          [](const std::string& text, const std::string& base_dir) {
            return bench::parse_suite(text, base_dir, "suite text");
          },
          py::arg("text"), py::arg("base_dir") = "")
      .def_readonly("name", &bench::Suite::name)
      .def_readonly("description", &bench::Suite::description)
      .def_property_readonly("run_count", &bench::Suite::run_count)
      .def_property_readonly("terrains",
                             [](const bench::Suite& s) {
                               std::vector<std::string> v;
                               for (const auto& t : s.terrains) v.push_back(t.name);
                               return v;
                             })
      .def_property_readonly("scorers",
                             [](const bench::Suite& s) {
                               std::vector<std::string> v;
                               for (const auto& k : s.scorers) v.push_back(k.label);
                               return v;
                             })
      .def("__repr__", [](const bench::Suite& s) {
        return "Suite('" + s.name + "', " + std::to_string(s.terrains.size()) + " terrains, " +
               std::to_string(s.run_count()) + " runs)";
      });

  py::class_<PyBenchResult>(m, "BenchResult", "The rows of a suite run, in run-id order.")
      .def_property_readonly(
          "rows",
          [](const PyBenchResult& r) {
            py::list rows;
            for (const auto& row : r.result.rows) rows.append(row_dict(row));
            return rows;
          },
          "one dict per run, with runs.csv's columns")
      .def_property_readonly("seconds", [](const PyBenchResult& r) { return r.result.seconds; })
      .def_property_readonly("pictures",
                             [](const PyBenchResult& r) {
                               std::vector<std::string> v;
                               for (const auto& p : r.result.pictures) v.push_back(p.file);
                               return v;
                             })
      .def_property_readonly(
          "csv", [](const PyBenchResult& r) { return bench::runs_csv(r.result.rows); },
          "runs.csv as text")
      .def_property_readonly(
          "summary",
          [](const PyBenchResult& r) { return bench::success_table(r.info, r.result.rows); },
          "the success table (Markdown)")
      .def(
          "write",
          [](const PyBenchResult& r, const std::string& out_dir) {
            bench::write_outputs(out_dir, r.info, r.result, r.shard, r.threads);
          },
          py::arg("out_dir"),
          "Writes runs.csv, summary.md, ompl.log, bench.json and the pictures, as footfall "
          "bench does.")
      .def("__repr__", [](const PyBenchResult& r) {
        return "BenchResult(" + std::to_string(r.result.rows.size()) + " runs, " +
               std::to_string(r.result.seconds) + " s)";
      });

  m.def(
      "run_suite",
      [](const bench::Suite& suite, int threads, const std::string& shard, bool pictures,
         const std::function<void(int, int)>& progress) {
        PyBenchResult out;
        out.info = bench::SuiteInfo::of(suite);
        out.shard = bench::parse_shard(shard);
        out.threads = threads;
        if (threads < 1) throw Error("run_suite: threads must be at least 1");
        bench::BenchOptions o;
        o.threads = threads;
        o.shard = out.shard;
        o.pictures = pictures;
        // The callback runs under the runner's lock; it takes the GIL, and a
        // Python exception in it stops the reports and is raised afterwards.
        std::optional<std::string> failed;
        if (progress)
          o.progress = [&](int done, int total) {
            if (failed) return;
            py::gil_scoped_acquire gil;
            try {
              progress(done, total);
            } catch (py::error_already_set& e) {
              failed = e.what();
            }
          };
        // The runs go on a thread of their own, so that this thread, which
        // holds the GIL between waits, sees Ctrl-C: Python's signal handlers
        // run only in the main thread, and only when it checks for them.
        std::atomic<bool> stop{false};
        o.stop = [&stop] { return stop.load(); };
        auto runner = std::async(std::launch::async, [&] { return bench::run_suite(suite, o); });
        for (;;) {
          {
            py::gil_scoped_release release;
            if (runner.wait_for(std::chrono::milliseconds(50)) == std::future_status::ready) break;
          }
          if (PyErr_CheckSignals() != 0) {  // KeyboardInterrupt, or a handler's exception
            stop = true;
            {
              py::gil_scoped_release release;
              runner.wait();  // the runs in flight finish; no new one starts
            }
            try {
              runner.get();
            } catch (...) {  // the interrupt is what the caller hears of
            }
            throw py::error_already_set();
          }
        }
        out.result = runner.get();
        if (failed) throw std::runtime_error("progress callback raised: " + *failed);
        return out;
      },
      py::arg("suite"), py::arg("threads") = 1, py::arg("shard") = "1/1",
      py::arg("pictures") = true, py::arg("progress") = nullptr,
      "Runs the suite's runs of one shard ('K/N') on `threads` threads, the GIL released. "
      "progress(done, total) is called after each run. Ctrl-C (or another signal whose "
      "handler raises) stops it within a second: no new run starts, the runs in flight "
      "finish, and the exception (KeyboardInterrupt) is raised.");

  m.def(
      "merge_bench",
      [](const std::vector<std::string>& dirs, const std::string& out_dir) {
        py::gil_scoped_release release;
        bench::merge_outputs(dirs, out_dir);
      },
      py::arg("dirs"), py::arg("out_dir"),
      "Combines shard output folders, as footfall bench merge.");

  m.def(
      "read_runs",
      [](const std::string& path) {
        py::list rows;
        for (const auto& row : bench::parse_runs_csv(io::read_file(path, "runs file"), path))
          rows.append(row_dict(row));
        return rows;
      },
      py::arg("path"), "The rows of a runs.csv, as run_suite gives them.");
}

}  // namespace footfall::python
