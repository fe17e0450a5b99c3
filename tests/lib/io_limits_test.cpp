// Reading and writing files safely: regular files under a limit, atomic
// writes that keep a file's mode and a symlink, and printable messages.

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "footfall/error.hpp"
#include "footfall/io/atomic_file.hpp"
#include "footfall/learning/trainer.hpp"
#include "footfall/learning/weights_io.hpp"
#include "test_support.hpp"

namespace footfall {
namespace {

using testing::expect_error;
using testing::TempDir;
namespace fs = std::filesystem;

TEST(Printable, EscapesControlBytesAndCapsTheLength) {
  EXPECT_EQ(printable("plain name.bt"), "plain name.bt");
  EXPECT_EQ(printable("a\x1b[31mb\n"), "a\\x1b[31mb\\x0a");
  EXPECT_EQ(printable("h\xc3\xb6he \xff"), "h\xc3\xb6he \\xff");  // UTF-8 kept, a stray byte not
  const std::string long_name(5000, 'x');
  const std::string p = printable(long_name);
  EXPECT_LT(p.size(), 240u);
  EXPECT_NE(p.find("5000 bytes"), std::string::npos);
  EXPECT_EQ(printable(printable("a\x07")), printable("a\x07"));
  EXPECT_EQ(quote_name("x\ty"), "'x\\x09y'");
}

TEST(Printable, EveryErrorMessageIsEscapedAndCapped) {
  // The Error itself escapes and caps, so a message is safe wherever it is
  // printed (the CLI, a Python exception, a library caller's log).
  EXPECT_STREQ(Error("file 'a\x1b[2Jb': bad").what(), "file 'a\\x1b[2Jb': bad");
  const Error long_one(std::string(5000, 'y'));
  EXPECT_LT(std::string(long_one.what()).size(), kMaxMessageBytes + 40);
  EXPECT_NE(std::string(long_one.what()).find("5000 bytes"), std::string::npos);
  try {  // a rethrown message is escaped once, not twice
    throw Error(std::string("outer: ") + Error("in\x07ner").what());
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "outer: in\\x07ner");
  }
}

TEST(ReadFile, RefusesWhatIsNotARegularFileSayingWhatItIs) {
  const TempDir dir;
  expect_error([&] { (void)io::read_file(dir.file("none"), "suite"); }, {"none", "no such file"});
  fs::create_directory(dir.file("d"));
  expect_error([&] { (void)io::read_file(dir.file("d"), "suite"); }, {"directory"});
  ASSERT_EQ(::mkfifo(dir.file("fifo").c_str(), 0600), 0);
  expect_error([&] { (void)io::read_file(dir.file("fifo"), "suite"); }, {"fifo", "FIFO"});
  fs::create_symlink("loop", dir.file("loop"));
  expect_error([&] { (void)io::read_file(dir.file("loop"), "suite"); }, {"symlink loop"});
  fs::create_symlink("gone", dir.file("dangling"));
  expect_error([&] { (void)io::read_file(dir.file("dangling"), "suite"); }, {"broken symlink"});
  expect_error([&] { (void)io::read_file("/dev/zero", "weights file"); }, {"/dev/zero", "device"});
}

TEST(ReadFile, RefusesAFileOverTheLimitBeforeReadingIt) {
  const TempDir dir;
  testing::write_text(dir.file("w.json"), std::string(100, ' '));
  expect_error([&] { (void)io::read_file(dir.file("w.json"), "weights file", 99); },
               {"w.json", "100 bytes", "over the limit of 99 bytes"});
  fs::resize_file(dir.file("w.json"), io::kMaxSmallInputBytes + 1);  // sparse
  expect_error([&] { (void)load_weights(dir.file("w.json")); },
               {"weights file", "over the limit of 67108864 bytes"});
}

TEST(AtomicWrite, KeepsTheModeOfTheFileItReplaces) {
  const TempDir dir;
  const std::string path = dir.file("out.json");
  testing::write_text(path, "old");
  ASSERT_EQ(::chmod(path.c_str(), 0600), 0);
  io::write_file_atomic(path, "new");
  EXPECT_EQ(testing::read_text(path), "new");
  struct stat st {};
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
}

TEST(AtomicWrite, WritesThroughASymlinkWhichStaysASymlink) {
  const TempDir dir;
  fs::create_directory(dir.file("real"));
  testing::write_text(dir.file("real/target.json"), "old");
  fs::create_symlink("real/target.json", dir.file("link.json"));
  io::write_file_atomic(dir.file("link.json"), "new");
  EXPECT_TRUE(fs::is_symlink(dir.file("link.json")));
  EXPECT_EQ(testing::read_text(dir.file("real/target.json")), "new");
  fs::create_symlink("loop.json", dir.file("loop.json"));
  expect_error([&] { io::write_file_atomic(dir.file("loop.json"), "x"); }, {"symlink loop"});
}

TEST(AtomicWrite, NeverOpensAPlantedTemporaryName) {
  // The temporary name is predictable (<target>.tmp.<pid>.<n>): one planted
  // there as a symlink must not be written through. Every name the writer
  // could try next is planted, so it refuses rather than follow one.
  const TempDir dir;
  testing::write_text(dir.file("victim"), "keep");
  const std::string path = dir.file("out.json");
  const std::string stem = path + ".tmp." + std::to_string(::getpid()) + ".";
  for (int k = 0; k < 3000; ++k) fs::create_symlink(dir.file("victim"), stem + std::to_string(k));
  expect_error([&] { io::write_file_atomic(path, "new"); }, {"out.json", "File exists"});
  EXPECT_EQ(testing::read_text(dir.file("victim")), "keep");
  EXPECT_FALSE(fs::exists(path));
}

TEST(AtomicWrite, WritesAFifoInPlaceAndLeavesItAFifo) {
  // Renaming a file over a FIFO or a device (/dev/stdout) would replace the
  // node itself; such an output is written into instead.
  const TempDir dir;
  const std::string fifo = dir.file("out.fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string got;
  std::thread reader([&] { got = testing::read_text(fifo); });
  io::write_file_atomic(fifo, "through the pipe");
  reader.join();
  EXPECT_EQ(got, "through the pipe");
  struct stat st {};
  ASSERT_EQ(::lstat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  EXPECT_NO_THROW(io::check_output_file(fifo, "option '--json'"));
  expect_error([&] { io::write_file_atomic(dir.file(""), "x"); }, {"is a directory"});
}

TEST(AtomicWrite, RootKeepsTheOwnerOfTheFileItReplaces) {
  if (::geteuid() != 0) GTEST_SKIP() << "only root can give a file to another user";
  const TempDir dir;
  const std::string path = dir.file("theirs.json");
  testing::write_text(path, "old");
  ASSERT_EQ(::chown(path.c_str(), 65534, 65534), 0);
  ASSERT_EQ(::chmod(path.c_str(), 0640), 0);
  io::write_file_atomic(path, "new");
  struct stat st {};
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_uid, 65534u);
  EXPECT_EQ(st.st_gid, 65534u);
  EXPECT_EQ(st.st_mode & 0777, 0640u);
  EXPECT_EQ(testing::read_text(path), "new");
}

TEST(OutputFile, IsCheckedBeforeAnyWork) {
  const TempDir dir;
  EXPECT_NO_THROW(io::check_output_file(dir.file("w.json"), "option '--out'"));
  expect_error([&] { io::check_output_file("/nonexistent/w.json", "option '--out'"); },
               {"option '--out'", "/nonexistent", "does not exist"});
  expect_error([&] { io::check_output_file(dir.file(""), "option '--json'"); }, {"directory"});
}

TEST(WeightsIoCounts, OutsideIntAreNamedNotTruncated) {
  const TempDir dir;
  const StepModel model = testing::flat_model(ComRule::kFixed);
  TrainOptions t;
  t.trajectories = 2;
  const TrainResult r = train_td0(model, t);
  const WeightsFile w{r.value, model.config().robot, model.config().grid, ComRule::kFixed,
                      t,       r.transitions,        r.diverged};
  save_checkpoint(dir.file("ck.json"), Checkpoint{w, 0, {}, {1, 2, 3, 4}});
  nlohmann::json j = nlohmann::json::parse(testing::read_text(dir.file("ck.json")));
  j["training"]["trajectories"] = 3567587328LL;  // −727379968 as a 32-bit int
  testing::write_text(dir.file("ck.json"), j.dump());
  expect_error([&] { (void)load_checkpoint(dir.file("ck.json")); },
               {"ck.json", "'trajectories' 3567587328 is outside 0..2147483647"});
}

}  // namespace
}  // namespace footfall
