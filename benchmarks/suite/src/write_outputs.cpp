// Writing a run's output folder, complete or partial, and reading a partial
// one back to resume it.

#include <algorithm>
#include <filesystem>

#include "footfall/error.hpp"
#include "footfall/io/atomic_file.hpp"
#include "output_files.hpp"
#include "report.hpp"

namespace footfall::bench {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// The pictures of a result, written into `dir`; their names sorted, as a merge lists them.
std::vector<std::string> write_pictures(const std::string& dir, const BenchResult& result) {
  std::vector<std::string> pictures;
  for (const Picture& picture : result.pictures) {
    io::write_file_atomic((fs::path(dir) / picture.file).string(), picture.png);
    pictures.push_back(picture.file);
  }
  std::sort(pictures.begin(), pictures.end());
  return pictures;
}

/// @throws Error saying how the folder's bench.json differs from `suite`'s `shard`.
void check_same_run(const json& bench, const SuiteInfo& suite, const Shard& shard) {
  const std::string name = bench.at("suite").get<std::string>();
  if (name != suite.name)
    throw Error("holds a run of suite " + quote_name(name) + ", not " + quote_name(suite.name));
  if (bench.at("suite_text").get<std::string>() != suite.text)
    throw Error("holds a run of another text of suite " + quote_name(suite.name) +
                " (the suite file changed since)");
  const long long index = bench.at("shard")[0].get<long long>();
  const long long count = bench.at("shard")[1].get<long long>();
  if (index != shard.index || count != shard.count)
    throw Error("holds shard " + std::to_string(index) + "/" + std::to_string(count) +
                ", not shard " + std::to_string(shard.index) + "/" + std::to_string(shard.count));
  const std::size_t total = bench.at("total_runs").get<std::size_t>();
  if (total != suite.total_runs)
    throw Error("holds a suite of " + std::to_string(total) + " runs, not " +
                std::to_string(suite.total_runs));
}

/// @throws Error naming an input whose hash differs, or one the suite no longer reads.
void check_same_inputs(const json& bench, const SuiteInfo& suite) {
  const json inputs = bench.value("inputs", json::object());
  for (const auto& [input, hash] : suite.inputs)
    if (!inputs.contains(input) || inputs.at(input).get<std::string>() != hash)
      throw Error("holds a run made with another version of the " + input + " (it changed since)");
  for (const auto& item : inputs.items()) {
    const std::string& input = item.key();  // a name, not a binding: lambdas capture it
    if (std::none_of(suite.inputs.begin(), suite.inputs.end(),
                     [&](const auto& known) { return known.first == input; }))
      throw Error("holds a run that read the " + input + ", which the suite no longer reads");
  }
}

/// The partial run's rows and pictures, checked against the count its bench.json gives.
void read_partial_run(ResumeState& state, const std::string& dir, const std::string& what,
                      long long runs, const std::vector<std::string>& pictures) {
  const std::string csv_path = (fs::path(dir) / kPartialRunsFile).string();
  state.rows = parse_runs_csv(io::read_file(csv_path, "partial runs file"), csv_path);
  if (static_cast<long long>(state.rows.size()) != runs)
    throw Error(what + ": " + std::string(kPartialRunsFile) + " holds " +
                std::to_string(state.rows.size()) + " runs, its bench.json says " +
                std::to_string(runs));
  for (const std::string& file : pictures)
    state.pictures.push_back(
        {file, io::read_file((fs::path(dir) / file).string(), "bench picture")});
  state.kind = ResumeState::Kind::kPartial;
}

}  // namespace

void write_all(const std::string& dir, const SuiteInfo& suite, const std::vector<RunRow>& in_rows,
               const std::vector<std::string>& pictures, const Shard& shard, int threads,
               double seconds) {
  const std::string csv = runs_csv(in_rows);
  // Everything else is computed from the rows as runs.csv holds them, so a
  // merge of shards writes what one unsharded run writes.
  const std::vector<RunRow> rows = parse_runs_csv(csv, "runs.csv");
  const fs::path folder(dir);
  io::write_file_atomic((folder / kRunsFile).string(), csv);
  const std::string summary = summary_markdown(suite, rows, pictures, seconds, threads);
  io::write_file_atomic((folder / "summary.md").string(), summary);
  io::write_file_atomic((folder / "ompl.log").string(), ompl_log(suite, rows, seconds));
  for (const ChartFile& chart : chart_files())
    io::write_file_atomic((folder / chart.file).string(), chart.draw(suite, rows));
  io::write_file_atomic((folder / kReportFile).string(),
                        report_html(suite.name, summary, [&](const std::string& file) {
                          return io::read_file((folder / file).string(), "bench picture");
                        }));
  io::write_file_atomic(
      (folder / "bench.json").string(),
      info_json(suite, shard, threads, seconds, rows.size(), pictures, true).dump(1) + "\n");
}

void write_outputs(const std::string& dir, const SuiteInfo& suite, const BenchResult& result,
                   const Shard& shard, int threads) {
  check_output_folder(dir, "output folder");
  write_folder_atomic(dir, [&](const std::string& tmp) {
    write_all(tmp, suite, result.rows, write_pictures(tmp, result), shard, threads, result.seconds);
  });
}

void write_partial_outputs(const std::string& dir, const SuiteInfo& suite,
                           const BenchResult& result, const Shard& shard, int threads) {
  check_output_folder(dir, "output folder");
  write_folder_atomic(dir, [&](const std::string& tmp) {
    const std::vector<std::string> pictures = write_pictures(tmp, result);
    const fs::path folder(tmp);
    io::write_file_atomic((folder / kPartialRunsFile).string(), runs_csv(result.rows));
    io::write_file_atomic(
        (folder / "bench.json").string(),
        info_json(suite, shard, threads, result.seconds, result.rows.size(), pictures, false)
                .dump(1) +
            "\n");
  });
}

ResumeState read_resume_state(const std::string& dir, const SuiteInfo& suite, const Shard& shard) {
  ResumeState state;
  std::error_code ec;
  if (!fs::exists(dir, ec) || (fs::is_directory(dir, ec) && fs::is_empty(dir, ec))) return state;
  const std::string what = "--resume: " + quote_name(dir);
  if (!is_output_folder(dir))
    throw Error(what + " is not a footfall bench output folder (no bench.json)");
  const json bench = read_bench_json(dir, what);
  bool complete = true;
  long long runs = 0;
  std::vector<std::string> pictures;
  try {
    check_same_run(bench, suite, shard);
    check_same_inputs(bench, suite);
    complete = bench.value("complete", true);
    runs = bench.at("runs").get<long long>();
    state.seconds = bench.at("seconds").get<double>();
    pictures = listed_pictures(bench);
  } catch (const json::exception& e) {
    throw Error(what + ": bench.json: missing or malformed field (" + e.what() + ")");
  } catch (const Error& e) {
    throw Error(what + " " + e.what());
  }
  if (complete) {
    state.kind = ResumeState::Kind::kComplete;
    return state;
  }
  read_partial_run(state, dir, what, runs, pictures);
  return state;
}

}  // namespace footfall::bench
