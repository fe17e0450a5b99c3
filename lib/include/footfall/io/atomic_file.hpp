#pragma once
/// @file
/// Crash-safe output: write to a temporary name beside the target, then rename.

#include <string>
#include <string_view>

namespace footfall::io {

/// Writes `contents` to `path` atomically: readers see the old file or the new
/// one, never a half-written one. @throws Error naming the path on failure.
void write_file_atomic(const std::string& path, std::string_view contents);

/// Reads a whole file. @param what names the input in error messages
/// ("weights file"). @throws Error when the file is missing or unreadable.
std::string read_file(const std::string& path, std::string_view what);

}  // namespace footfall::io
