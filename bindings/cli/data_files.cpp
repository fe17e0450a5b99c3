#include "data_files.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>

namespace footfall::cli {

std::string data_file(const std::string& relative) {
  if (const char* dir = std::getenv("FOOTFALL_DATA_DIR")) return std::string(dir) + "/" + relative;
  // Installed: <prefix>/bin/footfall and <prefix>/share/footfall/.
  char exe[4096];
  const ssize_t n = ::readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n > 0) {
    exe[n] = '\0';
    const auto installed =
        std::filesystem::path(exe).parent_path().parent_path() / "share" / "footfall" / relative;
    std::error_code ec;
    if (std::filesystem::exists(installed, ec)) return installed.string();
  }
  return std::string(FOOTFALL_SOURCE_DATA_DIR) + "/" + relative;
}

std::string default_weights_path() { return data_file("weights/navigation.json"); }

}  // namespace footfall::cli
