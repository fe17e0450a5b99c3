// bench.json: what ran (the suite's facts, the shard, counts, pictures), for
// resuming and merging.

#include "footfall/error.hpp"
#include "footfall/io/atomic_file.hpp"
#include "footfall/versions.hpp"
#include "output_files.hpp"

namespace footfall::bench {

using nlohmann::json;

json info_json(const SuiteInfo& suite, const Shard& shard, int threads, double seconds,
               std::size_t rows, const std::vector<std::string>& pictures, bool complete) {
  json info = suite_info_json(suite);
  info.update({{"format", "footfall.bench"},
               {"version", 1},
               {"footfall_version", std::string(footfall::version())},
               {"complete", complete},
               {"runs_file", complete ? kRunsFile : kPartialRunsFile},
               {"shard", {shard.index, shard.count}},
               {"threads", threads},
               {"seconds", seconds},
               {"runs", rows},
               {"pictures", pictures}});
  return info;
}

json read_bench_json(const std::filesystem::path& dir, const std::string& what) {
  const std::string info_path = (dir / "bench.json").string();
  try {
    return json::parse(io::read_file(info_path, "bench output", io::kMaxSmallInputBytes));
  } catch (const json::exception& e) {
    throw Error(what + ": '" + info_path + "' is not valid JSON (" + e.what() + ")");
  } catch (const Error&) {
    throw Error(what + ": '" + dir.string() + "' holds no bench.json (not a bench output folder)");
  }
}

std::vector<std::string> listed_pictures(const json& bench) {
  std::vector<std::string> pictures;
  for (const auto& picture : bench.at("pictures")) {
    const std::string file = picture.get<std::string>();
    if (!is_picture_name(file))
      throw Error("lists the picture name " + quote_name(file) +
                  ", which is not a plain plan_*.png file name");
    pictures.push_back(file);
  }
  return pictures;
}

}  // namespace footfall::bench
