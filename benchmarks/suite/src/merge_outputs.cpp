// Merging shard folders into one output folder.

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "footfall/error.hpp"
#include "footfall/io/atomic_file.hpp"
#include "output_files.hpp"

namespace footfall::bench {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// @throws Error when `out_dir` is one of the shard folders.
void check_out_is_no_shard(const std::vector<std::string>& dirs, const std::string& out_dir) {
  std::error_code ec;
  const fs::path out_canonical = fs::weakly_canonical(fs::absolute(out_dir), ec);
  for (const std::string& dir : dirs)
    if (fs::weakly_canonical(fs::absolute(dir), ec) == out_canonical)
      throw Error("bench merge: --out " + quote_name(out_dir) + " is the shard folder " +
                  quote_name(dir) + "; merge into a folder of its own");
}

/// The shards read so far.
struct Merge {
  SuiteInfo suite;
  std::vector<RunRow> rows;
  std::vector<std::pair<std::string, std::string>> pictures;  // (folder, file)
  std::set<long long> shards;
  long long count{0};
  int threads{0};
  double seconds{0.0};
  std::string first;  ///< the first shard's folder
  json first_inputs;

  /// Reads one shard's bench.json. @throws Error or json::exception saying what does not fit.
  void add_info(const std::string& dir, const json& bench) {
    if (bench.at("format") != "footfall.bench" || bench.at("version") != 1)
      throw Error("not a footfall.bench v1 file");
    if (!bench.value("complete", true))
      throw Error("is an interrupted run (" + std::to_string(bench.at("runs").get<long long>()) +
                  " runs done); finish it with footfall bench --resume first");
    const std::string text = bench.at("suite_text").get<std::string>();
    const long long index = bench.at("shard")[0].get<long long>();
    const long long n = bench.at("shard")[1].get<long long>();
    if (n < 1 || n > 100000 || index < 1 || index > n)
      throw Error("declares shard " + std::to_string(index) + "/" + std::to_string(n) +
                  ", which needs 1 ≤ K ≤ N ≤ 100000");
    const json inputs = bench.value("inputs", json::object());
    if (first.empty()) {
      first = dir;
      first_inputs = inputs;
      suite = suite_info_from_json(bench);
      count = n;
    } else if (text != suite.text || bench.at("suite").get<std::string>() != suite.name) {
      throw Error("comes from another suite than '" + first + "'");
    } else if (inputs != first_inputs) {
      throw Error("was run with other inputs (weights or terrain files) than '" + first + "'");
    } else if (n != count) {
      throw Error("is shard " + std::to_string(index) + "/" + std::to_string(n) + ", but '" +
                  first + "' is one of " + std::to_string(count));
    }
    if (!shards.insert(index).second)
      throw Error("shard " + std::to_string(index) + "/" + std::to_string(n) + " is given twice");
    threads = std::max(threads, bench.at("threads").get<int>());
    seconds += bench.at("seconds").get<double>();
    for (const std::string& file : listed_pictures(bench)) pictures.emplace_back(dir, file);
  }

  /// Reads one shard folder: its bench.json, then its runs.csv.
  void add_shard(const std::string& dir) {
    const std::string info_path = (fs::path(dir) / "bench.json").string();
    const json bench = read_bench_json(dir, "bench merge");
    try {
      add_info(dir, bench);
    } catch (const json::exception& e) {
      throw Error("bench merge: '" + info_path + "': missing or malformed field (" + e.what() +
                  ")");
    } catch (const Error& e) {
      const std::string message = e.what();
      throw Error(message.rfind("bench merge", 0) == 0 ? message
                                                       : "bench merge: '" + dir + "' " + message);
    }
    const std::string csv_path = (fs::path(dir) / kRunsFile).string();
    auto part = parse_runs_csv(io::read_file(csv_path, "bench output"), csv_path);
    rows.insert(rows.end(), std::make_move_iterator(part.begin()),
                std::make_move_iterator(part.end()));
  }

  /// Sorts the rows by id. @throws Error for a shard, or a run, missing or given twice.
  void check_whole() {
    if (static_cast<long long>(shards.size()) != count)
      throw Error("bench merge: " + std::to_string(shards.size()) + " of " + std::to_string(count) +
                  " shards given");
    std::sort(rows.begin(), rows.end(),
              [](const RunRow& a, const RunRow& b) { return a.run_id < b.run_id; });
    for (std::size_t id = 0; id < rows.size(); ++id)
      if (rows[id].run_id != id)
        throw Error("bench merge: run " + std::to_string(id) +
                    (id < rows.size() && rows[id].run_id < id ? " appears twice" : " is missing"));
    if (rows.size() != suite.total_runs)
      throw Error("bench merge: " + std::to_string(rows.size()) + " runs, the suite has " +
                  std::to_string(suite.total_runs));
  }
};

}  // namespace

void merge_outputs(const std::vector<std::string>& dirs, const std::string& out_dir) {
  if (dirs.empty()) throw Error("bench merge: no shard folders given");
  check_output_folder(out_dir, "bench merge: --out");
  check_out_is_no_shard(dirs, out_dir);
  Merge merge;
  for (const std::string& dir : dirs) merge.add_shard(dir);
  merge.check_whole();
  std::map<std::string, std::string> by_file;  // sorted by name, as write_outputs lists them
  for (const auto& [dir, file] : merge.pictures) by_file[file] = dir;
  // Into a temporary folder first: a picture that cannot be read leaves nothing.
  write_folder_atomic(out_dir, [&](const std::string& tmp) {
    std::vector<std::string> files;
    for (const auto& [file, dir] : by_file) {
      io::write_file_atomic((fs::path(tmp) / file).string(),
                            io::read_file((fs::path(dir) / file).string(), "bench picture"));
      files.push_back(file);
    }
    write_all(tmp, merge.suite, merge.rows, files, Shard{1, 1}, merge.threads, merge.seconds);
  });
}

}  // namespace footfall::bench
