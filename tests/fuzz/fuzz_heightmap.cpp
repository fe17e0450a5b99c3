// Heightmap import: PGM (P5, 8/16 bit), CSV and IHMC height-map JSON.
#include <cstdint>

#include "footfall/error.hpp"
#include "footfall/terrain/heightmap.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const char* const kSuffixes[] = {".pgm", ".csv", ".json"};
  const char* suffix = kSuffixes[data[0] % 3];
  const std::string path = footfall::fuzz::input_file(data + 1, size - 1, suffix);
  try {
    if (data[0] % 3 == 2) {
      (void)footfall::terrain::read_ihmc_heightmap(path);
    } else {
      footfall::terrain::HeightmapImport import;
      (void)footfall::terrain::read_heightmap(path, import);
    }
  } catch (const footfall::Error&) {
  }
  return 0;
}
