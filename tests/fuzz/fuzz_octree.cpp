// .bt / .ot loading (OctoMap behind footfall's own pre-validation), then the
// summary and, for small trees, the foothold sampler.
#include <cstdint>

#include "footfall/error.hpp"
#include "footfall/terrain/terrain.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const char* suffix = (data[0] & 1) ? ".ot" : ".bt";
  const std::string path = footfall::fuzz::input_file(data + 1, size - 1, suffix);
  try {
    const footfall::terrain::Terrain t = footfall::terrain::Terrain::load(path);
    (void)t.info();
    footfall::terrain::SampleOptions o;
    o.foothold.max_bytes = 8u << 20;  // a damaged header may declare huge bounds
    (void)t.sample(o);
  } catch (const footfall::Error&) {
  }
  return 0;
}
