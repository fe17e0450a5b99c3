// Suite manifests and runs.csv (what footfall bench and bench merge read).
#include <cstdint>
#include <string>

#include "footfall/bench/outputs.hpp"
#include "footfall/bench/suite.hpp"
#include "footfall/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    // No base folder: manifest entries resolve nowhere, so only the text is parsed.
    const footfall::bench::Suite s = footfall::bench::parse_suite(text, "", "fuzz");
    (void)s.run_count();
  } catch (const footfall::Error&) {
  }
  try {
    (void)footfall::bench::runs_csv(footfall::bench::parse_runs_csv(text, "fuzz"));
  } catch (const footfall::Error&) {
  }
  try {
    (void)footfall::bench::parse_shard(text);
  } catch (const footfall::Error&) {
  }
  return 0;
}
