#pragma once
// Where the tool finds the files it ships under data/ (weights, suites).

#include <string>

namespace footfall::cli {

/// A file under data/: in $FOOTFALL_DATA_DIR, else the installed
/// share/footfall beside the tool, else the source tree's data/.
[[nodiscard]] std::string data_file(const std::string& relative);
/// data/weights/navigation.json, found as data_file finds it.
[[nodiscard]] std::string default_weights_path();

}  // namespace footfall::cli
