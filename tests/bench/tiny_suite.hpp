#pragma once
// The small suite the bench tests run: two generated kinds, two pairs each,
// three scorers (12 runs); and runs.csv without its timings, for comparing.

#include <cstddef>
#include <sstream>
#include <string>

#include "footfall/bench/outputs.hpp"

namespace footfall::bench::testing {

/// The suite's text, named `name`, with `extra` top-level keys (each ending in a comma).
inline std::string tiny_suite(const std::string& name = "tiny", const std::string& extra = "") {
  return R"({"format": "footfall.suite", "version": 1, "name": ")" + name + R"(",)" + extra + R"(
    "budget": {"max_steps": 150, "max_time_s": 60},
    "scorers": ["hand", "zero", {"name": "rand", "type": "random"}],
    "compare": ["hand", "zero"],
    "terrains": [{"generate": {"kinds": ["flat", "stairs_up"], "difficulty": 0.3},
                  "pairs": {"random": 2, "seed": 3, "start_box": [0.4, -0.2, 0.5, 0.2],
                            "goal_box": [3.0, -0.3, 3.1, 0.3]}}]})";
}

/// runs.csv without its timing columns.
inline std::string without_timings(const std::string& csv) {
  std::istringstream in(csv);
  std::string line, out;
  const std::size_t keep = csv_columns().size() - timing_columns().size();
  while (std::getline(in, line)) {
    std::size_t pos = 0;
    for (std::size_t k = 0; k < keep; ++k) pos = line.find(',', pos) + 1;
    out += line.substr(0, pos) + "\n";
  }
  return out;
}

}  // namespace footfall::bench::testing
