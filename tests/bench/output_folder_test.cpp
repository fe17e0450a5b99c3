// A bench output folder is written as a whole, and an interrupted run resumes
// to the rows of an uninterrupted one.

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>

#include "footfall/bench/outputs.hpp"
#include "footfall/bench/suite.hpp"
#include "test_support.hpp"
#include "tiny_suite.hpp"

namespace footfall::bench {
namespace {

namespace fs = std::filesystem;
using footfall::bench::testing::tiny_suite;
using footfall::bench::testing::without_timings;
using footfall::testing::expect_error;
using footfall::testing::read_text;
using footfall::testing::TempDir;
using footfall::testing::write_text;

const std::string kBenchJson = R"({"format": "footfall.bench"})";

/// Names in a folder.
std::set<std::string> listing(const std::string& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

/// A folder footfall wrote: bench.json, runs.csv and one picture.
void old_outputs(const std::string& dir) {
  fs::create_directories(dir);
  write_text(dir + "/bench.json", kBenchJson);
  write_text(dir + "/runs.csv", "old rows\n");
  write_text(dir + "/plan_old_hand.png", "old picture");
}

TEST(OutputFolder, FootfallsFilesAreKnownByName) {
  for (const char* name :
       {"runs.csv", "runs.partial.csv", "summary.md", "report.html", "ompl.log", "bench.json",
        "success.png", "margin.png", "time_per_plan.png", "steps_per_metre.png",
        "plan_flat_hand.png", "runs.csv.tmp.1234", "plan_flat_hand.png.tmp.99"})
    EXPECT_TRUE(is_output_file(name)) << name;
  for (const char* name : {"notes.txt", "runs.csv.bak", "plan_x.txt", "summary.md~", "sub"})
    EXPECT_FALSE(is_output_file(name)) << name;
}

TEST(OutputFolder, ReplacesTheFolderAsAWholeAndKeepsTheUsersFiles) {
  const TempDir tmp;
  const std::string dir = tmp.file("out");
  write_folder_atomic(dir, [](const std::string& d) {
    write_text(d + "/bench.json", kBenchJson);
    write_text(d + "/runs.csv", "first\n");
  });
  EXPECT_EQ(read_text(dir + "/runs.csv"), "first\n");
  EXPECT_EQ(listing(tmp.file("")), (std::set<std::string>{"out"}));  // no temporary left

  // The user's own file and folder stay; footfall's old files are replaced.
  write_text(dir + "/notes.txt", "mine");
  fs::create_directories(dir + "/extra");
  write_text(dir + "/extra/more.txt", "also mine");
  write_text(dir + "/plan_stale_hand.png", "from an older suite");
  fs::permissions(dir, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec);
  write_folder_atomic(dir, [](const std::string& d) {
    write_text(d + "/bench.json", kBenchJson);
    write_text(d + "/runs.csv", "second\n");
  });
  EXPECT_EQ(listing(dir), (std::set<std::string>{"bench.json", "runs.csv", "notes.txt", "extra"}));
  EXPECT_EQ(read_text(dir + "/runs.csv"), "second\n");
  EXPECT_EQ(read_text(dir + "/notes.txt"), "mine");
  EXPECT_EQ(read_text(dir + "/extra/more.txt"), "also mine");
  EXPECT_EQ(fs::status(dir).permissions() & fs::perms::all,
            fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec);
  EXPECT_EQ(listing(tmp.file("")), (std::set<std::string>{"out"}));

  // An empty folder is taken over; "dir/." names the folder itself.
  fs::create_directories(tmp.file("empty"));
  write_folder_atomic(tmp.file("empty") + "/.", [](const std::string& d) {
    write_text(d + "/runs.csv", "into the empty one\n");
  });
  EXPECT_EQ(read_text(tmp.file("empty/runs.csv")), "into the empty one\n");
}

TEST(OutputFolder, AFailedWriteLeavesTheOldFolderAndNothingElse) {
  const TempDir tmp;
  const std::string dir = tmp.file("out");
  old_outputs(dir);
  expect_error(
      [&] {
        write_folder_atomic(dir, [](const std::string& d) {
          write_text(d + "/runs.csv", "new rows\n");
          throw Error("the summary could not be written");
        });
      },
      {"the summary could not be written"});
  EXPECT_EQ(listing(dir), (std::set<std::string>{"bench.json", "runs.csv", "plan_old_hand.png"}));
  EXPECT_EQ(read_text(dir + "/runs.csv"), "old rows\n");
  EXPECT_EQ(listing(tmp.file("")), (std::set<std::string>{"out"}));
  // And a folder that was not there is still not there.
  EXPECT_THROW(write_folder_atomic(tmp.file("new"),
                                   [](const std::string&) { throw std::runtime_error("x"); }),
               std::runtime_error);
  EXPECT_FALSE(fs::exists(tmp.file("new")));
  EXPECT_EQ(listing(tmp.file("")), (std::set<std::string>{"out"}));
}

TEST(OutputFolder, AProcessKilledWhileWritingLeavesTheOldFolderWhole) {
  const TempDir tmp;
  const std::string dir = tmp.file("out");
  old_outputs(dir);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {  // killed between two files: no unwinding, no cleanup
    write_folder_atomic(dir, [](const std::string& d) {
      write_text(d + "/runs.csv", "new rows\n");
      ::_exit(9);
    });
    ::_exit(0);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 9) << status;
  // The old folder as it was: no new runs.csv beside the old bench.json.
  EXPECT_EQ(listing(dir), (std::set<std::string>{"bench.json", "runs.csv", "plan_old_hand.png"}));
  EXPECT_EQ(read_text(dir + "/runs.csv"), "old rows\n");
  EXPECT_EQ(read_text(dir + "/bench.json"), kBenchJson);
  // The half-written folder is beside it, under a temporary name.
  std::vector<std::string> siblings;
  for (const std::string& name : listing(tmp.file("")))
    if (name != "out") siblings.push_back(name);
  ASSERT_EQ(siblings.size(), 1U);
  EXPECT_EQ(siblings[0].rfind("out.tmp-", 0), 0U) << siblings[0];
  EXPECT_EQ(read_text(tmp.file(siblings[0]) + "/runs.csv"), "new rows\n");
}

TEST(OutputFolder, AFolderOfOtherFilesIsRefused) {
  const TempDir tmp;
  const std::string dir = tmp.file("papers");
  fs::create_directories(dir);
  write_text(dir + "/draft.tex", "mine");
  expect_error([&] { check_output_folder(dir, "option '--out'"); },
               {"option '--out'", "papers", "holds files and no footfall bench.json"});
  expect_error([&] { write_folder_atomic(dir, [](const std::string&) {}); },
               {"papers", "holds files and no footfall bench.json"});
  EXPECT_EQ(listing(dir), (std::set<std::string>{"draft.tex"}));
  // A bench.json of another format does not make it footfall's.
  write_text(dir + "/bench.json", R"({"format": "other"})");
  EXPECT_FALSE(is_output_folder(dir));
  EXPECT_THROW(check_output_folder(dir, "option '--out'"), Error);
}

TEST(OutputFolder, AFailedMergeLeavesNoFilesBehind) {
  const Suite s = parse_suite(tiny_suite(), "", "tiny");
  const SuiteInfo info = SuiteInfo::of(s);
  const TempDir tmp;
  for (int k : {1, 2})
    write_outputs(tmp.file("s" + std::to_string(k)), info,
                  run_suite(s, {.threads = 1, .shard = {k, 2}}), {k, 2}, 1);
  // A picture the shard lists is gone: found only while copying.
  const std::string s1 = tmp.file("s1"), s2 = tmp.file("s2"), m = tmp.file("m");
  std::vector<std::string> pictures;
  for (const std::string& name : listing(s2))
    if (name.starts_with("plan_")) pictures.push_back(name);
  ASSERT_FALSE(pictures.empty());
  fs::remove(s2 + "/" + pictures.back());
  expect_error([&] { merge_outputs({s1, s2}, m); }, {pictures.back()});
  EXPECT_FALSE(fs::exists(m));
  EXPECT_EQ(listing(tmp.file("")), (std::set<std::string>{"s1", "s2"}));
  // Over an earlier merge: that one stays as it was.
  write_text(s2 + "/" + pictures.back(), "a picture");
  merge_outputs({s1, s2}, m);
  const std::string merged = read_text(m + "/runs.csv");
  fs::remove(s2 + "/" + pictures.back());
  expect_error([&] { merge_outputs({s1, s2}, m); }, {pictures.back()});
  EXPECT_EQ(read_text(m + "/runs.csv"), merged);
  EXPECT_EQ(read_text(m + "/" + pictures.back()), "a picture");
  EXPECT_EQ(listing(tmp.file("")), (std::set<std::string>{"s1", "s2", "m"}));
}

TEST(Resume, AStoppedRunResumesToTheRowsOfAnUninterruptedOne) {
  const Suite s = parse_suite(tiny_suite(), "", "tiny");
  const SuiteInfo info = SuiteInfo::of(s);
  const BenchResult whole = run_suite(s, {.threads = 2});
  ASSERT_TRUE(whole.complete);

  // Stopped once 4 runs are done: no new run starts after that.
  std::atomic<int> done{0};
  BenchOptions o{.threads = 2};
  o.progress = [&](int d, int) { done = d; };
  o.stop = [&] { return done >= 4; };
  const BenchResult part = run_suite(s, o);
  EXPECT_FALSE(part.complete);
  EXPECT_GE(part.rows.size(), 4U);
  EXPECT_LT(part.rows.size(), s.run_count());
  const TempDir tmp;
  const std::string dir = tmp.file("out");
  write_partial_outputs(dir, info, part, {}, 2);
  EXPECT_FALSE(fs::exists(dir + "/runs.csv"));
  EXPECT_FALSE(fs::exists(dir + "/summary.md"));
  expect_error([&] { merge_outputs({dir}, tmp.file("m")); }, {"interrupted run"});

  const ResumeState state = read_resume_state(dir, info, {});
  ASSERT_EQ(state.kind, ResumeState::Kind::kPartial);
  EXPECT_EQ(without_timings(runs_csv(state.rows)), without_timings(runs_csv(part.rows)));
  BenchOptions again{.threads = 1};
  again.done = state.rows;
  again.done_pictures = state.pictures;
  int calls = 0, first = -1;
  again.progress = [&](int d, int) {
    if (calls++ == 0) first = d;
  };
  const BenchResult rest = run_suite(s, again);
  EXPECT_TRUE(rest.complete);
  EXPECT_GT(first, static_cast<int>(part.rows.size()) - 1);  // counts the runs kept
  EXPECT_EQ(without_timings(runs_csv(rest.rows)), without_timings(runs_csv(whole.rows)));
  std::vector<std::string> a, b;
  for (const Picture& p : whole.pictures) a.push_back(p.file);
  for (const Picture& p : rest.pictures) b.push_back(p.file);
  EXPECT_EQ(a, b);
  write_outputs(dir, info, rest, {}, 1);
  EXPECT_FALSE(fs::exists(dir + "/runs.partial.csv"));
  EXPECT_EQ(read_resume_state(dir, info, {}).kind, ResumeState::Kind::kComplete);
  EXPECT_EQ(read_resume_state(tmp.file("nothing"), info, {}).kind, ResumeState::Kind::kNothing);
}

TEST(Resume, APartialFolderOfAnotherRunIsRefusedNamingTheMismatch) {
  const Suite s = parse_suite(tiny_suite(), "", "tiny");
  const SuiteInfo info = SuiteInfo::of(s);
  BenchOptions o{.threads = 1};
  int done = 0;
  o.progress = [&](int d, int) { done = d; };
  o.stop = [&] { return done >= 2; };
  const BenchResult part = run_suite(s, o);
  const TempDir tmp;
  const std::string dir = tmp.file("out");
  write_partial_outputs(dir, info, part, {}, 1);

  const Suite other = parse_suite(tiny_suite("other"), "", "other");
  expect_error([&] { (void)read_resume_state(dir, SuiteInfo::of(other), {}); },
               {"out", "suite 'tiny', not 'other'"});
  const Suite edited = parse_suite(tiny_suite() + " ", "", "tiny");
  expect_error([&] { (void)read_resume_state(dir, SuiteInfo::of(edited), {}); },
               {"another text of suite 'tiny'"});
  expect_error(
      [&] {
        (void)read_resume_state(dir, info, {1, 2});
      },
      {"holds shard 1/1, not shard 1/2"});
  SuiteInfo changed = info;
  changed.inputs.emplace_back("weights file of scorer 'learned'", "0123456789abcdef");
  expect_error([&] { (void)read_resume_state(dir, changed, {}); },
               {"another version of the weights file of scorer 'learned'"});

  // Rows that are not the suite's runs of their ids.
  std::vector<RunRow> rows = part.rows;
  rows[0].seed = 7;
  expect_error([&] { check_done_rows(s, {}, rows); }, {"run 0", "seed '7'"});
  rows = part.rows;
  rows[1].terrain = "moon";
  expect_error([&] { check_done_rows(s, {}, rows); }, {"run 1", "terrain 'moon'"});
  expect_error([&] { check_done_rows(s, {2, 2}, part.rows); }, {"run 0", "not in shard 2/2"});
  rows = part.rows;
  rows.push_back(rows[0]);
  expect_error([&] { check_done_rows(s, {}, rows); }, {"there twice"});
}

}  // namespace
}  // namespace footfall::bench
