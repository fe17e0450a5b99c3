// Weights JSON and training checkpoints.
#include <cstdint>
#include <string>

#include "footfall/error.hpp"
#include "footfall/learning/weights_io.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const footfall::WeightsFile w = footfall::weights_from_json(text, "fuzz");
    (void)footfall::weights_to_json(w);
  } catch (const footfall::Error&) {
  }
  try {
    (void)footfall::load_checkpoint(footfall::fuzz::input_file(data, size, ".ckpt.json"));
  } catch (const footfall::Error&) {
  }
  return 0;
}
