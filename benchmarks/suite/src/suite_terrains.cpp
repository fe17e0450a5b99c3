// A suite's terrain entries: generated ({generate: …}), picked from a
// terrain manifest ({manifest: …}) or read from a file ({file: …}).

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string_view>

#include "footfall/error.hpp"
#include "footfall/io/atomic_file.hpp"
#include "footfall/model/action_grid.hpp"
#include "footfall/model/robot_model.hpp"
#include "suite_terrains.hpp"

namespace footfall::bench::manifest {

namespace {

using std::string_view_literals::operator""sv;
namespace fs = std::filesystem;

// The keys of each kind of terrain entry, of a generator and of a terrain
// manifest: what the readers below read.
constexpr std::array kGenerateEntryKeys{"generate"sv, "prefix"sv,   "pairs"sv,
                                        "robot"sv,    "feasible"sv, "sample"sv};
constexpr std::array kManifestEntryKeys{"manifest"sv, "names"sv,    "kinds"sv, "pairs"sv,
                                        "robot"sv,    "feasible"sv, "sample"sv};
constexpr std::array kFileEntryKeys{"file"sv,  "name"sv,  "kind"sv,     "difficulty"sv,
                                    "pairs"sv, "robot"sv, "feasible"sv, "sample"sv};
constexpr std::array kGeneratorKeys{"kind"sv,
                                    "kinds"sv,
                                    "difficulty"sv,
                                    "difficulties"sv,
                                    "seed"sv,
                                    "length"sv,
                                    "width"sv,
                                    "cell"sv,
                                    "scale"sv,
                                    "start_pad"sv,
                                    "end_pad"sv,
                                    "step_height"sv,
                                    "step_height_x_max_step"sv,
                                    "gap"sv,
                                    "gap_x_step_reach"sv,
                                    "corridor_width"sv,
                                    "corridor_width_x_body_width"sv};
constexpr std::array kManifestKeys{"format"sv, "version"sv, "note"sv, "terrains"sv};
constexpr std::array kManifestTerrainKeys{"name"sv,   "file"sv,    "kind"sv,  "difficulty"sv,
                                          "source"sv, "licence"sv, "robot"sv, "start"sv,
                                          "goal"sv,   "sample"sv};

/// The furthest one foot moves forward in one step: the action grid's last
/// row at the robot's grid cell [m].
double step_reach_m(const std::string& grid, const RobotModel& robot) {
  const ActionGrid actions = action_grid_preset(grid, robot.grid_cell_m);
  return (actions.first_row + actions.rows - 1) * actions.cell_m;
}

/// A size of the generator in metres, given either as `key` [m] or as
/// `key_x_<unit>` (a multiple of the robot's `unit_m`); 0 when neither is there.
double size_m(const Where& where, const json& generator, const std::string& field,
              const std::string& key, const std::string& unit, double unit_m, double hi_m) {
  const std::string relative = key + "_x_" + unit;
  if (generator.contains(key) && generator.contains(relative))
    where.fail(field + "." + relative, "give '" + key + "' or '" + relative + "', not both");
  if (generator.contains(key))
    return number(where, generator.at(key), field + "." + key, 0.0, hi_m);
  if (generator.contains(relative))
    return unit_m *
           number(where, generator.at(relative), field + "." + relative, 0.0, hi_m / unit_m);
  return 0.0;
}

/// The generator options of a `generate` entry for one kind and the entry's
/// robot; robot-relative sizes are turned into metres here.
terrain::GeneratorOptions generator_options(const Where& where, const json& generator,
                                            const std::string& field, const std::string& kind,
                                            const RobotModel& robot, const std::string& grid) {
  terrain::GeneratorOptions o;
  try {
    o.kind = terrain::terrain_kind_from_string(kind);
  } catch (const Error& err) {
    where.fail(field, err.what());
  }
  const auto optional_number = [&](const char* key, double& value, double lo, double hi) {
    if (generator.contains(key))
      value = number(where, generator.at(key), field + "." + key, lo, hi);
  };
  if (generator.contains("seed")) o.seed = seed(where, generator.at("seed"), field + ".seed");
  optional_number("length", o.length_m, 0.5, 200.0);
  optional_number("width", o.width_m, 0.5, 200.0);
  optional_number("cell", o.cell_m, 0.002, 1.0);
  optional_number("scale", o.scale, 0.1, 10.0);
  optional_number("start_pad", o.start_pad_m, 0.0, 200.0);
  optional_number("end_pad", o.end_pad_m, 0.0, 200.0);
  o.step_height_m =
      size_m(where, generator, field, "step_height", "max_step", robot.max_step_height_m, 1.0);
  o.gap_m = size_m(where, generator, field, "gap", "step_reach", step_reach_m(grid, robot), 200.0);
  o.corridor_width_m =
      size_m(where, generator, field, "corridor_width", "body_width", robot.body_width_m, 200.0);
  try {
    o.validate();
  } catch (const Error& err) {
    where.fail(field, err.what());
  }
  return o;
}

/// Reads the terrain entries one by one into the suite.
class TerrainReader {
 public:
  TerrainReader(const Where& where, const std::string& base_dir, const std::string& default_robot,
                Suite& suite)
      : where_(where), base_dir_(base_dir), default_robot_(default_robot), suite_(suite) {}

  void read(const json& entry, const std::string& field) {
    if (!entry.is_object()) where_.fail(field, "must be an object");
    const std::string robot = entry.contains("robot")
                                  ? string(where_, entry.at("robot"), field + ".robot")
                                  : default_robot_;
    if (entry.contains("generate"))
      read_generated(entry, field, robot);
    else if (entry.contains("manifest"))
      read_manifest_entry(entry, field, robot);
    else if (entry.contains("file"))
      read_file_entry(entry, field, robot);
    else
      where_.fail(field, "needs 'generate', 'manifest' or 'file'");
  }

 private:
  /// Checks a terrain, draws its pairs (the entry's "pairs", with `given`
  /// from a manifest entry) and appends it.
  void add(TerrainCase terrain, const json& entry, const std::string& field,
           const std::vector<StartGoal>& given) {
    terrain.pairs = pairs_of(where_, member(where_, entry, field, "pairs"), field + ".pairs",
                             suite_.terrains.size(), given);
    check_name(where_, field + ".name", terrain.name);
    check_name(where_, field + ".kind", terrain.kind);
    if (entry.contains("feasible")) {
      if (!entry.at("feasible").is_boolean())
        where_.fail(field + ".feasible", "must be true or false");
      terrain.feasible = entry.at("feasible").get<bool>();
    }
    (void)robot_of(field, terrain.robot);
    if (!names_.insert(terrain.name).second)
      where_.fail(field, "the terrain name '" + terrain.name + "' is used twice");
    suite_.terrains.push_back(std::move(terrain));
  }

  RobotModel robot_of(const std::string& field, const std::string& name) const {
    try {
      return robot_preset(name);
    } catch (const Error& e) {
      where_.fail(field + ".robot", e.what());
    }
  }

  /// {kinds: "all" | [..] | kind: K}
  std::vector<std::string> generated_kinds(const json& generator, const std::string& field) const {
    std::vector<std::string> kinds;
    if (generator.contains("kinds") && generator.at("kinds") == "all") {
      for (auto kind : terrain::curriculum_kind_names()) kinds.emplace_back(kind);
    } else if (generator.contains("kinds") && generator.at("kinds").is_array()) {
      for (std::size_t k = 0; k < generator.at("kinds").size(); ++k)
        kinds.push_back(
            string(where_, generator.at("kinds")[k], field + ".kinds[" + std::to_string(k) + "]"));
    } else {
      kinds.push_back(string(where_, member(where_, generator, field, "kind"), field + ".kind"));
    }
    return kinds;
  }

  /// {difficulties: [..] | difficulty: D}
  std::vector<double> generated_difficulties(const json& generator,
                                             const std::string& field) const {
    std::vector<double> difficulties;
    if (!generator.contains("difficulties")) {
      difficulties.push_back(number(where_, member(where_, generator, field, "difficulty"),
                                    field + ".difficulty", 0.0, 1.0));
      return difficulties;
    }
    const json& listed = generator.at("difficulties");
    if (!listed.is_array() || listed.empty())
      where_.fail(field + ".difficulties", "must be a non-empty array");
    for (std::size_t k = 0; k < listed.size(); ++k)
      difficulties.push_back(
          number(where_, listed[k], field + ".difficulties[" + std::to_string(k) + "]", 0.0, 1.0));
    return difficulties;
  }

  /// {generate: {kinds, difficulties, seed, sizes…}, prefix}: one terrain per kind and difficulty.
  void read_generated(const json& entry, const std::string& field, const std::string& robot) {
    known_keys(where_, entry, kGenerateEntryKeys, field);
    const json& generator = entry.at("generate");
    const std::string generate_field = field + ".generate";
    known_keys(where_, generator, kGeneratorKeys, generate_field);
    const std::vector<std::string> kinds = generated_kinds(generator, generate_field);
    const std::vector<double> difficulties = generated_difficulties(generator, generate_field);
    const terrain::SampleOptions sample =
        sample_options(where_, entry.value("sample", json()), field + ".sample");
    const std::string prefix =
        entry.contains("prefix") ? string(where_, entry.at("prefix"), field + ".prefix") + "_" : "";
    for (const std::string& kind : kinds) {
      terrain::GeneratorOptions options = generator_options(where_, generator, generate_field, kind,
                                                            robot_of(field, robot), suite_.grid);
      for (double difficulty : difficulties) {
        options.difficulty = difficulty;
        char name[64];
        std::snprintf(name, sizeof name, "%s_d%02d", kind.c_str(),
                      static_cast<int>(std::lround(difficulty * 10)));
        TerrainCase terrain;
        terrain.name = prefix + name;
        terrain.kind = kind;
        terrain.difficulty = difficulty;
        terrain.generator = options;
        terrain.robot = robot;
        terrain.sample = sample;
        add(std::move(terrain), entry, field, {});
      }
    }
  }

  /// Entries of a terrain manifest (data/terrains/manifest.json), by name or kind.
  void read_manifest_entry(const json& entry, const std::string& field, const std::string& robot) {
    const std::string path =
        resolve(base_dir_, string(where_, entry.at("manifest"), field + ".manifest"));
    const json manifest =
        parse_json(io::read_file(path, "terrain manifest"), "terrain manifest '" + path + "'");
    known_keys(where_, entry, kManifestEntryKeys, field);
    const Where in_manifest{"terrain manifest '" + path + "'"};
    if (!manifest.is_object() || !manifest.contains("terrains") ||
        !manifest.at("terrains").is_array())
      in_manifest.fail("terrains", "must be an array");
    known_keys(in_manifest, manifest, kManifestKeys, "");
    std::set<std::string> wanted_names, wanted_kinds;
    if (entry.contains("names"))
      for (const auto& n : entry.at("names"))
        wanted_names.insert(string(where_, n, field + ".names"));
    if (entry.contains("kinds"))
      for (const auto& n : entry.at("kinds"))
        wanted_kinds.insert(string(where_, n, field + ".kinds"));
    if (wanted_names.empty() && wanted_kinds.empty())
      where_.fail(field, "a manifest entry needs 'names' or 'kinds'");
    std::set<std::string> found;
    for (std::size_t k = 0; k < manifest.at("terrains").size(); ++k) {
      const json& listed = manifest.at("terrains")[k];
      const std::string listed_field = "terrains[" + std::to_string(k) + "]";
      known_keys(in_manifest, listed, kManifestTerrainKeys, listed_field);
      const std::string name = string(
          in_manifest, member(in_manifest, listed, listed_field, "name"), listed_field + ".name");
      const std::string kind = string(
          in_manifest, member(in_manifest, listed, listed_field, "kind"), listed_field + ".kind");
      if (!wanted_names.count(name) && !wanted_kinds.count(kind)) continue;
      found.insert(name);
      found.insert(kind);
      read_manifest_terrain(entry, field, robot, in_manifest, listed, listed_field,
                            fs::path(path).parent_path());
    }
    for (const auto& name : wanted_names)
      if (!found.count(name)) where_.fail(field + ".names", "'" + name + "' is not in " + path);
    for (const auto& kind : wanted_kinds)
      if (!found.count(kind))
        where_.fail(field + ".kinds", "no terrain of kind '" + kind + "' in " + path);
  }

  /// One terrain the manifest lists, as the suite's entry picks it.
  void read_manifest_terrain(const json& entry, const std::string& field, const std::string& robot,
                             const Where& in_manifest, const json& listed,
                             const std::string& listed_field, const fs::path& manifest_dir) {
    TerrainCase terrain;
    terrain.name = listed.at("name").get<std::string>();
    terrain.kind = listed.at("kind").get<std::string>();
    if (listed.contains("difficulty") && listed.at("difficulty").is_number())
      terrain.difficulty = listed.at("difficulty").get<double>();
    terrain.file =
        (manifest_dir / string(in_manifest, member(in_manifest, listed, listed_field, "file"),
                               listed_field + ".file"))
            .lexically_normal()
            .string();
    // The suite entry's robot and sampling win over the manifest's.
    terrain.robot = !entry.contains("robot") && listed.contains("robot")
                        ? string(in_manifest, listed.at("robot"), listed_field + ".robot")
                        : robot;
    terrain.sample =
        entry.contains("sample")
            ? sample_options(where_, entry.at("sample"), field + ".sample")
            : sample_options(in_manifest, listed.value("sample", json()), listed_field + ".sample");
    std::vector<StartGoal> given;
    if (listed.contains("start") && listed.contains("goal"))
      given.push_back(start_goal(in_manifest, listed, listed_field));
    add(std::move(terrain), entry, field, given);
  }

  /// {file, name, kind, difficulty}: one terrain read from a file.
  void read_file_entry(const json& entry, const std::string& field, const std::string& robot) {
    known_keys(where_, entry, kFileEntryKeys, field);
    TerrainCase terrain;
    terrain.file = resolve(base_dir_, string(where_, entry.at("file"), field + ".file"));
    terrain.name = entry.contains("name") ? string(where_, entry.at("name"), field + ".name")
                                          : fs::path(terrain.file).stem().string();
    terrain.kind =
        entry.contains("kind") ? string(where_, entry.at("kind"), field + ".kind") : "file";
    if (entry.contains("difficulty"))
      terrain.difficulty = number(where_, entry.at("difficulty"), field + ".difficulty", 0.0, 1.0);
    terrain.robot = robot;
    terrain.sample = sample_options(where_, entry.value("sample", json()), field + ".sample");
    add(std::move(terrain), entry, field, {});
  }

  const Where& where_;
  const std::string& base_dir_;
  const std::string& default_robot_;
  Suite& suite_;
  std::set<std::string> names_;
};

}  // namespace

void read_terrains(const Where& where, const json& terrains, const std::string& base_dir,
                   const std::string& default_robot, Suite& suite) {
  if (!terrains.is_array() || terrains.empty()) where.fail("terrains", "must be a non-empty array");
  TerrainReader reader(where, base_dir, default_robot, suite);
  for (std::size_t i = 0; i < terrains.size(); ++i)
    reader.read(terrains[i], "terrains[" + std::to_string(i) + "]");
}

}  // namespace footfall::bench::manifest
