// The output folder: which folders may be one, which files are footfall's,
// and replacing a folder as a whole.

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>
#include <set>

#include "footfall/error.hpp"
#include "footfall/io/atomic_file.hpp"
#include "output_files.hpp"

namespace footfall::bench {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// The folder itself or, when it does not exist yet, its nearest existing ancestor.
fs::path existing_ancestor(const fs::path& dir) {
  fs::path p = fs::absolute(dir);
  std::error_code ec;
  while (!fs::exists(p, ec) && p.has_parent_path() && p.parent_path() != p) p = p.parent_path();
  return p;
}

/// `/`, a top-level system folder (or its merged-/usr twin) or anything
/// under /proc or /sys.
bool is_system_folder(const fs::path& p) {
  static const std::set<std::string> kSystem = {"/",    "/bin",     "/boot",    "/dev",
                                                "/etc", "/proc",    "/sbin",    "/sys",
                                                "/usr", "/usr/bin", "/usr/sbin"};
  const std::string s = p.lexically_normal().string();
  const std::string t = s.size() > 1 && s.back() == '/' ? s.substr(0, s.size() - 1) : s;
  const fs::path q(t);
  const bool lib = q.filename().string().rfind("lib", 0) == 0 &&
                   (q.parent_path() == "/" || q.parent_path() == "/usr");
  return kSystem.contains(t) || lib || t.rfind("/proc/", 0) == 0 || t.rfind("/sys/", 0) == 0;
}

/// The folder a path names, symlinks resolved, without a trailing separator.
fs::path folder_path(const std::string& dir) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(dir), ec);
  if (ec) p = fs::absolute(dir).lexically_normal();
  while (p.filename().empty() && p.has_parent_path() && p.parent_path() != p) p = p.parent_path();
  return p;
}

bool is_nonempty_folder(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(dir, ec) && !fs::is_empty(dir, ec);
}

/// A new, empty folder `<target><infix>XXXXXX` beside `target`.
fs::path make_sibling(const fs::path& target, std::string_view infix) {
  static constexpr char kChars[] = "abcdefghijklmnopqrstuvwxyz0123456789";
  std::random_device rd;
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::string name = target.filename().string() + std::string(infix);
    for (int k = 0; k < 6; ++k) name += kChars[rd() % (sizeof kChars - 1)];
    const fs::path p = target.parent_path() / name;
    if (::mkdir(p.c_str(), 0777) == 0) return p;
    if (errno != EEXIST)
      throw Error("output folder " + quote_name(target.string()) + ": cannot create " +
                  quote_name(p.string()) + ": " + std::strerror(errno));
  }
  throw Error("output folder " + quote_name(target.string()) + ": no free temporary name");
}

/// Moves the named entries from one folder to another (same file system).
void move_entries(const fs::path& from, const fs::path& to, const std::vector<std::string>& names) {
  for (const std::string& n : names) fs::rename(from / n, to / n);
}

/// Removes what footfall wrote in a replaced folder, then the folder if that
/// left it empty (anything else in it stays).
void remove_old_outputs(const fs::path& old) {
  std::error_code ec;
  std::vector<fs::path> ours;
  for (const auto& e : fs::directory_iterator(old, ec))
    if (is_output_file(e.path().filename().string()) && !e.is_directory(ec))
      ours.push_back(e.path());
  for (const fs::path& p : ours) fs::remove(p, ec);
  fs::remove(old, ec);  // fails, harmlessly, when something else is left
}

/// A folder being replaced by `tmp`, a filled sibling; `name` names it in errors.
struct Replacement {
  fs::path target, tmp;
  std::string name;

  /// Removes the temporary folder and throws.
  [[noreturn]] void fail(const std::string& what, int err) const {
    std::error_code ec;
    fs::remove_all(tmp, ec);
    throw Error(name + ": " + what + ": " + std::strerror(err));
  }
};

/// Whether `target` holds files to replace. @throws Error when it is a file
/// or a folder of someone else's files.
bool check_replaceable(const fs::path& target, const std::string& name) {
  if (target == target.root_path()) throw Error(name + " is the root folder");
  std::error_code ec;
  fs::create_directories(target.parent_path(), ec);
  if (ec) throw Error(name + ": " + ec.message());
  if (fs::exists(target, ec) && !fs::is_directory(target, ec))
    throw Error(name + " is a file, not a folder");
  const bool replace = is_nonempty_folder(target);
  if (replace && !is_output_folder(target.string()))
    throw Error(name + " holds files and no footfall bench.json; choose a new or empty folder");
  return replace;
}

/// A temporary sibling of `target` with its mode, filled by `fill`; removed when `fill` throws.
fs::path filled_sibling(const fs::path& target,
                        const std::function<void(const std::string& tmp_dir)>& fill) {
  std::error_code ec;
  const bool exists = fs::exists(target, ec);
  const fs::path tmp = make_sibling(target, ".tmp-");
  struct stat old_mode {};
  if (exists && ::stat(target.c_str(), &old_mode) == 0)
    ::chmod(tmp.c_str(), old_mode.st_mode & 07777);
  try {
    fill(tmp.string());
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
  return tmp;
}

/// Moves the user's own entries of the old folder into the new one, so that
/// no reader of the new folder misses them; returns their names.
std::vector<std::string> move_user_entries(const Replacement& r) {
  std::error_code ec;
  std::vector<std::string> theirs;
  for (const auto& entry : fs::directory_iterator(r.target, ec))
    if (!is_output_file(entry.path().filename().string()))
      theirs.push_back(entry.path().filename().string());
  if (ec) r.fail("cannot list it", ec.value());
  try {
    move_entries(r.target, r.tmp, theirs);
  } catch (const fs::filesystem_error& e) {
    std::vector<std::string> back;
    for (const std::string& entry : theirs)
      if (fs::exists(r.tmp / entry, ec)) back.push_back(entry);
    move_entries(r.tmp, r.target, back);
    r.fail("cannot move its other files into the new folder", e.code().value());
  }
  return theirs;
}

/// Without an atomic exchange (NFS, some FUSE folders): the old folder goes
/// aside, the new one takes its name; for that moment there is neither.
void replace_in_two_renames(const Replacement& r, const std::vector<std::string>& theirs) {
  const fs::path old = make_sibling(r.target, ".old-");
  if (::rename(r.target.c_str(), old.c_str()) == 0) {
    if (::rename(r.tmp.c_str(), r.target.c_str()) == 0) {
      remove_old_outputs(old);
      return;
    }
    const int err = errno;
    ::rename(old.c_str(), r.target.c_str());
    move_entries(r.tmp, r.target, theirs);
    r.fail("cannot rename the new folder into place", err);
  }
  const int err = errno;
  std::error_code ec;
  fs::remove(old, ec);
  move_entries(r.tmp, r.target, theirs);
  r.fail("cannot rename the old folder aside", err);
}

/// The new folder takes the old one's place, which then holds the old files
/// and is cleared; the user's entries go back when that fails.
void exchange_into_place(const Replacement& r, const std::vector<std::string>& theirs) {
  if (::renameat2(AT_FDCWD, r.tmp.c_str(), AT_FDCWD, r.target.c_str(), RENAME_EXCHANGE) == 0) {
    remove_old_outputs(r.tmp);
    return;
  }
  const int err = errno;
  if (err == EINVAL || err == ENOSYS || err == ENOTSUP) return replace_in_two_renames(r, theirs);
  move_entries(r.tmp, r.target, theirs);
  r.fail("cannot exchange the new folder with the old one", err);
}

}  // namespace

bool is_output_file(std::string_view name) {
  static constexpr std::array<std::string_view, 6> kFiles = {
      kRunsFile, kPartialRunsFile, "summary.md", "ompl.log", "bench.json", kReportFile};
  const auto is = [&](std::string_view file) {
    // Or a temporary name of io::write_file_atomic left by a killed write.
    return name == file ||
           (name.starts_with(file) && name.substr(file.size()).starts_with(".tmp."));
  };
  if (std::any_of(kFiles.begin(), kFiles.end(), is)) return true;
  const std::span<const ChartFile> charts = chart_files();
  if (std::any_of(charts.begin(), charts.end(),
                  [&](const ChartFile& chart) { return is(chart.file); }))
    return true;
  return is_picture_name(name) || (name.find(".png.tmp.") != std::string_view::npos &&
                                   is_picture_name(name.substr(0, name.find(".png.tmp.") + 4)));
}

bool is_output_folder(const std::string& dir) {
  const fs::path info = fs::path(dir) / "bench.json";
  if (!io::regular_file_problem(info.string()).empty()) return false;
  try {
    const json j =
        json::parse(io::read_file(info.string(), "bench output", io::kMaxSmallInputBytes));
    return j.is_object() && j.value("format", std::string()) == "footfall.bench";
  } catch (const std::exception&) {
    return false;
  }
}

void write_folder_atomic(const std::string& dir,
                         const std::function<void(const std::string& tmp_dir)>& fill) {
  const fs::path target = folder_path(dir);
  const std::string name = "output folder " + quote_name(dir);
  const bool replace = check_replaceable(target, name);
  const Replacement replacement{target, filled_sibling(target, fill), name};
  if (!replace) {  // missing or empty: rename(2) replaces an empty folder
    if (::rename(replacement.tmp.c_str(), target.c_str()) != 0)
      replacement.fail("cannot rename the new folder into place", errno);
    return;
  }
  exchange_into_place(replacement, move_user_entries(replacement));
}

void check_output_folder(const std::string& dir, std::string_view what) {
  const std::string name = std::string(what) + " " + quote_name(dir);
  if (dir.empty()) throw Error(std::string(what) + ": the folder name is empty");
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw Error(name + " is a file, not a folder");
  const fs::path given = fs::absolute(dir);
  const fs::path canonical = fs::weakly_canonical(given, ec);
  if (is_system_folder(given) || (!ec && is_system_folder(canonical)))
    throw Error(name + " is a system folder (" + canonical.string() +
                "); choose a folder of its own");
  if (is_nonempty_folder(dir) && !is_output_folder(dir))
    throw Error(name +
                " holds files and no footfall bench.json (not a bench output folder); footfall "
                "replaces its output folder as a whole, so choose a new or empty folder");
  // The folder is replaced by a sibling: its parent must take new entries.
  const fs::path base = existing_ancestor(folder_path(dir).parent_path());
  if (!fs::is_directory(base, ec))
    throw Error(name + ": " + quote_name(base.string()) + " is not a folder");
  if (::access(base.c_str(), W_OK | X_OK) != 0)
    throw Error(name + ": " + quote_name(base.string()) + " is not writable");
}

bool is_picture_name(std::string_view name) {
  if (!name.starts_with("plan_") || !name.ends_with(".png") || name.size() > 200) return false;
  if (name.find("..") != std::string_view::npos) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
  });
}

}  // namespace footfall::bench
