#pragma once
/// @file
/// Crash-safe output: write to a temporary name beside the target, then rename.
/// Bounded input: files are read only when they are regular and under a limit.

#include <cstdint>
#include <string>
#include <string_view>

namespace footfall::io {

/// The largest file read_file() reads unless told otherwise (1 GiB).
inline constexpr std::uintmax_t kMaxInputBytes = std::uintmax_t{1} << 30;

/// The largest weights, checkpoint or suite file footfall reads (64 MiB;
/// real ones are a few kilobytes).
inline constexpr std::uintmax_t kMaxSmallInputBytes = std::uintmax_t{64} << 20;

/// Writes `contents` to `path` atomically: readers see the old file or the new
/// one, never a half-written one. The new contents go to a fresh temporary
/// file beside the target (created exclusively, 0600 while an old file's
/// contents are replaced), which is then renamed over it.
///
/// An existing file keeps its mode (and, when root writes, its owner and
/// group). A symlink is written through: its target (the end of a chain) is
/// replaced and the link stays a link, so a link into a shared or versioned
/// folder keeps pointing where it did; replacing the link itself would
/// silently detach it. A FIFO or a device (`/dev/stdout`) is written in place,
/// never renamed over. @throws Error naming the path.
void write_file_atomic(const std::string& path, std::string_view contents);

/// Reads a whole file. @param what names the input in error messages
/// ("weights file"). @throws Error when the file is missing, not a regular
/// file (a directory, FIFO, device or symlink loop, each named), unreadable
/// or larger than `max_bytes`; nothing is read before those checks.
std::string read_file(const std::string& path, std::string_view what,
                      std::uintmax_t max_bytes = kMaxInputBytes);

/// Why `path` cannot be read as a regular file ("no such file", "is a
/// directory, not a file", "is a FIFO, not a regular file", "is a symlink
/// loop", ...), or "" when it is a regular file.
std::string regular_file_problem(const std::string& path);

/// Checks, before any work, that an output file can be written at `path`:
/// its folder exists and is writable, and `path` is not a folder.
/// @param what names the output ("option '--out'"). @throws Error.
void check_output_file(const std::string& path, std::string_view what);

}  // namespace footfall::io
