#include "footfall/io/atomic_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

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

std::string temporary_name(const std::string& path) {
  return path + ".tmp." + std::to_string(::getpid());
}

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

/// Gives the temporary file the mode of the file it replaces, if any.
void keep_mode(const std::string& target, const std::string& tmp) {
  struct stat old {};
  if (::stat(target.c_str(), &old) == 0) ::chmod(tmp.c_str(), old.st_mode & 07777);
}

}  // namespace

void write_file_atomic(const std::string& path, std::string_view contents) {
  if (path.empty()) throw Error("output path is empty");
  const std::string target = write_target(path);
  const std::string tmp = temporary_name(target);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error("cannot write " + quote_name(path) + ": " + std::strerror(errno));
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw Error("cannot write " + quote_name(path) + ": write failed");
    }
  }
  keep_mode(target, tmp);
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw Error("cannot write " + quote_name(path) + ": " + ec.message());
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
  fs::path parent = fs::path(write_target(path)).parent_path();
  if (parent.empty()) parent = ".";
  if (!fs::is_directory(parent, ec))
    throw Error(name + ": the folder " + quote_name(parent.string()) + " does not exist");
  if (::access(parent.c_str(), W_OK | X_OK) != 0)
    throw Error(name + ": the folder " + quote_name(parent.string()) + " is not writable");
}

}  // namespace footfall::io
