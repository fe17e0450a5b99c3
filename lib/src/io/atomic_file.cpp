#include "footfall/io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "footfall/error.hpp"

namespace footfall::io {

namespace fs = std::filesystem;

namespace {

/// The file a write to `path` replaces: a symlink (or chain) is followed to
/// its target, so the link itself survives the rename.
std::string write_target(const std::string& path) {
  fs::path p(path);
  for (int hops = 0; hops < 40; ++hops) {
    std::error_code ec;
    if (!fs::is_symlink(fs::symlink_status(p, ec))) return p.string();
    const fs::path to = fs::read_symlink(p, ec);
    if (ec) return p.string();
    p = to.is_absolute() ? to : p.parent_path() / to;
  }
  throw Error("cannot write " + quote_name(path) + ": a symlink loop");
}

/// Writes all of `contents` to `fd`; false (errno set) on failure.
bool write_all(int fd, std::string_view contents) {
  while (!contents.empty()) {
    const ssize_t n = ::write(fd, contents.data(), contents.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    contents.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

/// Creates a new temporary file beside `target` with `mode` (less the umask),
/// named `<target>.tmp.<pid>.<n>`. O_EXCL: a name that exists, perhaps a
/// symlink planted in a shared folder, is never opened. -1 on failure.
int create_temporary(const std::string& target, mode_t mode, std::string& name) {
  static std::atomic<unsigned> counter{0};
  for (int attempt = 0; attempt < 100; ++attempt) {
    name = target + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
    const int fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, mode);
    if (fd >= 0 || errno != EEXIST) return fd;
  }
  return -1;
}

/// A FIFO, a device or a socket (`/dev/stdout`, `/dev/null`) is written in
/// place: renaming a file over it would replace the device node itself.
void write_in_place(const std::string& path, std::string_view contents) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) throw Error("cannot write " + quote_name(path) + ": " + std::strerror(errno));
  const bool ok = write_all(fd, contents);
  const int saved = errno;
  if (::close(fd) != 0 || !ok)
    throw Error("cannot write " + quote_name(path) + ": " + std::strerror(ok ? errno : saved));
}

}  // namespace

void write_file_atomic(const std::string& path, std::string_view contents) {
  if (path.empty()) throw Error("output path is empty");
  struct stat old {};
  const bool exists = ::stat(path.c_str(), &old) == 0;
  if (exists && S_ISDIR(old.st_mode))
    throw Error("cannot write " + quote_name(path) + ": it is a directory, not a file");
  if (exists && !S_ISREG(old.st_mode)) return write_in_place(path, contents);
  const std::string target = write_target(path);
  // The old file's contents may be private: the temporary stays 0600 until it
  // has the old file's owner and mode. A new file gets 0666 less the umask.
  std::string tmp;
  const int fd = create_temporary(target, exists ? 0600 : 0666, tmp);
  if (fd < 0) throw Error("cannot write " + quote_name(path) + ": " + std::strerror(errno));
  bool ok = write_all(fd, contents);
  if (ok && exists) {
    // Root keeps the old owner; anyone else keeps the group when allowed to.
    const uid_t uid = ::geteuid() == 0 ? old.st_uid : static_cast<uid_t>(-1);
    if (::fchown(fd, uid, old.st_gid) != 0) {
      // not allowed: the file is the writer's own, with the old mode below
    }
    ok = ::fchmod(fd, old.st_mode & 07777) == 0;
  }
  const int saved = errno;
  if (::close(fd) != 0 || !ok) {
    const int err = ok ? errno : saved;
    ::unlink(tmp.c_str());
    throw Error("cannot write " + quote_name(path) + ": " + std::strerror(err));
  }
  if (::rename(tmp.c_str(), target.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw Error("cannot write " + quote_name(path) + ": " + std::strerror(err));
  }
}

std::string regular_file_problem(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno == ELOOP) return "is a symlink loop";
    if (errno == ENOENT || errno == ENOTDIR) {
      struct stat link {};
      if (::lstat(path.c_str(), &link) == 0) return "is a broken symlink (its target is missing)";
      return "no such file";
    }
    return std::string("cannot read: ") + std::strerror(errno);
  }
  if (S_ISREG(st.st_mode)) return "";
  if (S_ISDIR(st.st_mode)) return "is a directory, not a file";
  if (S_ISFIFO(st.st_mode)) return "is a FIFO, not a regular file";
  if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) return "is a device, not a regular file";
  if (S_ISSOCK(st.st_mode)) return "is a socket, not a regular file";
  return "is not a regular file";
}

std::string read_file(const std::string& path, std::string_view what, std::uintmax_t max_bytes) {
  const std::string name = std::string(what) + " " + quote_name(path);
  if (const std::string problem = regular_file_problem(path); !problem.empty())
    throw Error(name + ": " + problem);
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > max_bytes)
    throw Error(name + ": " + std::to_string(size) + " bytes, over the limit of " +
                std::to_string(max_bytes) + " bytes");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(name + ": cannot open: " + std::strerror(errno));
  std::ostringstream buffer;
  buffer << in.rdbuf();
  std::string bytes = buffer.str();
  if (bytes.size() > max_bytes)  // the file grew while it was read
    throw Error(name + ": over the limit of " + std::to_string(max_bytes) + " bytes");
  return bytes;
}

void check_output_file(const std::string& path, std::string_view what) {
  const std::string name = "cannot write " + quote_name(path) + " (" + std::string(what) + ")";
  if (path.empty()) throw Error(std::string(what) + ": the output path is empty");
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw Error(name + ": it is a directory, not a file");
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {  // written in place
    if (::access(path.c_str(), W_OK) != 0) throw Error(name + ": " + std::strerror(errno));
    return;
  }
  fs::path parent = fs::path(write_target(path)).parent_path();
  if (parent.empty()) parent = ".";
  if (!fs::is_directory(parent, ec))
    throw Error(name + ": the folder " + quote_name(parent.string()) + " does not exist");
  if (::access(parent.c_str(), W_OK | X_OK) != 0)
    throw Error(name + ": the folder " + quote_name(parent.string()) + " is not writable");
}

}  // namespace footfall::io
