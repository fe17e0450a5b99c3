#pragma once
// Shared by the libFuzzer targets: a temporary file holding the input, for
// the readers that take a path. Only footfall::Error may leave a reader;
// anything else (another exception, a crash, a sanitizer report) is a bug.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

namespace footfall::fuzz {

/// Writes the input to a per-process temporary file with `suffix`.
inline std::string input_file(const std::uint8_t* data, std::size_t size, const char* suffix) {
  const std::string path = "/tmp/footfall-fuzz-" + std::to_string(::getpid()) + suffix;
  if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
    if (size > 0) std::fwrite(data, 1, size, f);
    std::fclose(f);
  }
  return path;
}

}  // namespace footfall::fuzz
