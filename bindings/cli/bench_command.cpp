// footfall bench: run a benchmark suite over terrain datasets; merge shards.

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "args.hpp"
#include "commands.hpp"
#include "data_files.hpp"
#include "footfall/bench/outputs.hpp"
#include "footfall/bench/suite.hpp"
#include "footfall/error.hpp"
#include "interrupt.hpp"
#include "progress.hpp"

namespace footfall::cli {

namespace {

Args bench_args() {
  return Args(
      "footfall bench --suite S --out DIR [--threads N] [--shard K/N] [--resume]\n"
      "       footfall bench merge --out DIR SHARD_DIR...",
      "Runs every (terrain, start-goal pair, scorer, COM rule, seed) of a suite and writes "
      "runs.csv, summary.md, ompl.log and pictures into DIR, replacing DIR as a whole. "
      "SIGINT or SIGTERM stops the run within a second: DIR then holds the runs finished "
      "(runs.partial.csv, bench.json marked incomplete), the exit status is 130, and the "
      "same command with --resume finishes it. `merge` combines the folders of a sharded "
      "run into one.",
      {
          {"suite", "S",
           "a suite file (a path or *.json), or the name of a shipped one: default, smoke "
           "(data/suites/NAME.json)",
           "default"},
          {"out", "DIR", "output folder (created)", ""},
          {"threads", "N", "worker threads", "2", whole(1, 256)},
          {"shard", "K/N", "run only shard K of N (runs whose id is K-1 mod N)", "1/1"},
          {"no-pictures", "", "skip the plan pictures (the plots are still drawn)", ""},
          {"quiet", "", "no progress output", ""},
          {"resume", "",
           "continue the interrupted run in DIR: keep the runs its runs.partial.csv holds and "
           "run the rest, to the same outputs as an uninterrupted run (the suite, its files "
           "and --shard must be the ones it ran with: exit 2 otherwise); a missing or empty "
           "DIR starts from the beginning, a finished one is left as it is",
           ""},
      });
}

std::string suite_path(const std::string& s) {
  if (s.find('/') != std::string::npos || s.ends_with(".json")) return s;
  return data_file("suites/" + s + ".json");
}

int merge(std::span<char* const> argv) {
  Args a("footfall bench merge --out DIR SHARD_DIR...",
         "Combines the output folders of `footfall bench --shard K/N` (every K of one N, one "
         "suite) into DIR: runs.csv in run order, and the summary, OMPL log and plots recomputed "
         "from it.",
         {{"out", "DIR", "output folder (created)"}, {"quiet", "", "no progress output"}});
  a.positional("SHARD_DIR", true);
  a.parse(argv);
  if (a.help_requested()) {
    std::cout << a.help();
    return 0;
  }
  const std::string out = a.str("out");
  const std::vector<std::string> dirs = a.words("SHARD_DIR");
  const bool quiet = a.flag("quiet");
  if (out.empty()) throw Error("footfall bench merge needs --out DIR");
  if (dirs.empty()) throw Error("footfall bench merge needs the shard folders");
  bench::merge_outputs(dirs, out);
  if (!quiet) std::fprintf(stderr, "merged %zu shard folders into %s\n", dirs.size(), out.c_str());
  std::printf("wrote %s/runs.csv, summary.md, ompl.log and pictures\n", out.c_str());
  return 0;
}

}  // namespace

int bench_command(std::span<char* const> argv) {
  if (!argv.empty() && std::string(argv[0]) == "merge") return merge(argv.subspan(1));
  Args a = bench_args();
  a.parse(argv);
  if (a.help_requested()) {
    std::cout << a.help();
    return 0;
  }
  if (!a.given("out")) throw Error("footfall bench needs --out DIR");
  bench::check_output_folder(a.str("out"), "option '--out'");  // before any run
  const bench::Suite suite = bench::load_suite(suite_path(a.str("suite")));
  bench::check_run_count(suite);
  bench::BenchOptions o;
  o.threads = static_cast<int>(a.integer("threads"));
  o.shard = bench::parse_shard(a.str("shard"));
  o.pictures = !a.flag("no-pictures");
  const std::string out = a.str("out");
  const bench::SuiteInfo info = bench::SuiteInfo::of(suite);
  double earlier_seconds = 0.0;
  if (a.flag("resume")) {
    bench::ResumeState state = bench::read_resume_state(out, info, o.shard);
    if (state.kind == bench::ResumeState::Kind::kComplete) {
      std::printf("%s already holds the finished run of suite %s; nothing to resume\n", out.c_str(),
                  suite.name.c_str());
      return 0;
    }
    try {
      bench::check_done_rows(suite, o.shard, state.rows);
    } catch (const Error& e) {
      throw Error("--resume: " + quote_name(out + "/runs.partial.csv") + ": " + e.what());
    }
    o.done = std::move(state.rows);
    o.done_pictures = std::move(state.pictures);
    earlier_seconds = state.seconds;
  }
  int total = 0;
  for (std::size_t id = 0; id < suite.run_count(); ++id) total += o.shard.contains(id);
  // SIGINT and SIGTERM only set a flag: no new run starts, the runs in
  // flight finish, and the runs done so far are kept for --resume.
  const InterruptGuard interrupts;
  o.stop = [] { return interrupted(); };
  Progress bar("suite " + suite.name, total, a.flag("quiet"));
  o.progress = [&](int done, int) { bar.update(done); };
  bench::BenchResult r = bench::run_suite(suite, o);
  r.seconds += earlier_seconds;
  bar.finish();
  if (!r.complete) {
    bench::write_partial_outputs(out, info, r, o.shard, o.threads);
    std::string again = "footfall bench --suite " + a.str("suite") + " --out " + out;
    if (a.given("shard")) again += " --shard " + a.str("shard");
    std::fprintf(stderr,
                 "footfall: interrupted after %zu of %d runs; %s/runs.partial.csv holds "
                 "them. Resume with: %s --resume\n",
                 r.rows.size(), total, out.c_str(), again.c_str());
    return 130;
  }
  bench::write_outputs(out, info, r, o.shard, o.threads);
  std::printf("Suite %s: %zu runs%s in %.1f s on %d threads\n\n%s\n", suite.name.c_str(),
              r.rows.size(), o.shard.count > 1 ? (" (shard " + a.str("shard") + ")").c_str() : "",
              r.seconds, o.threads, bench::success_table(info, r.rows).c_str());
  std::printf("wrote %s/summary.md, runs.csv, ompl.log and %zu pictures\n", a.str("out").c_str(),
              r.pictures.size() + 2);
  return 0;
}

}  // namespace footfall::cli
