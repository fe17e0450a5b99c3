// footfall terrain gen | import | info | sample

#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "commands.hpp"
#include "footfall/error.hpp"
#include "footfall/io/atomic_file.hpp"
#include "footfall/io/image.hpp"
#include "footfall/name_table.hpp"
#include "footfall/terrain/generators.hpp"
#include "footfall/terrain/heightmap.hpp"
#include "footfall/terrain/terrain.hpp"
#include "model_options.hpp"

namespace footfall::cli {

namespace {

constexpr const char* kUsage =
    "usage: footfall terrain <gen|import|info|sample> [options]\n"
    "\n"
    "  gen      generate a terrain: --kind K --difficulty D --seed S --out F.bt\n"
    "  import   voxelise a heightmap (PGM, CSV) or an IHMC height map (JSON) into F.bt\n"
    "  info     summarise a terrain file: cell, bounds, leaves, heights, valid footholds\n"
    "  sample   sample a terrain into footholds: CSV table, PGM heights or PNG picture\n"
    "\n"
    "  footfall terrain <sub> --help   explains every option\n";

constexpr int kPictureSide = 900;  // pixels along the longer side

void require_octree_name(const std::string& path) {
  if (!path.ends_with(".bt") && !path.ends_with(".ot"))
    throw Error("option '--out': '" + path + "' must end in .bt or .ot");
}

/// The terrain FILE `a` was given (after parsing, help not asked for).
std::string terrain_file(const Args& a, const char* sub) {
  const std::vector<std::string> file = a.words("FILE");
  if (file.empty())
    throw Error(std::string("footfall terrain ") + sub + " needs a terrain FILE (.bt or .ot)");
  return file.front();
}

void write_picture(const FootholdMap& map, const std::string& path) {
  io::draw_foothold_map(map, kPictureSide).write_png(path);
}

void print_info(const std::string& file, const terrain::Terrain& t, const FootholdMap& map,
                bool json) {
  const terrain::OctreeInfo info = t.info();
  const Eigen::Vector2d range = map.height_range();
  std::vector<std::size_t> reasons(foothold_reason_names().size(), 0);  // one per reason
  for (const auto& c : map.cells()) ++reasons[static_cast<std::size_t>(c.reason)];
  if (json) {
    nlohmann::json why = nlohmann::json::object();
    for (std::size_t k = 0; k < reasons.size(); ++k)
      why[std::string(foothold_reason_names()[k])] = reasons[k];
    const nlohmann::json j = {
        {"file", file},
        {"resolution", info.resolution_m},
        {"cell", map.geometry().cell_m},
        {"leaf_count", info.leaf_count},
        {"occupied_leaf_count", info.occupied_leaf_count},
        {"min", {info.min_W.x(), info.min_W.y(), info.min_W.z()}},
        {"max", {info.max_W.x(), info.max_W.y(), info.max_W.z()}},
        {"grid", {map.geometry().nx, map.geometry().ny}},
        {"height_range",
         {std::isfinite(range[0]) ? nlohmann::json(range[0]) : nlohmann::json(),
          std::isfinite(range[1]) ? nlohmann::json(range[1]) : nlohmann::json()}},
        {"valid_fraction", map.valid_fraction()},
        {"cells_by_reason", why},
        {"bytes_per_cell", sizeof(FootholdCell)}};
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::printf("%s\n", file.c_str());
  std::printf("  octree resolution  %.4f m, %zu leaves (%zu occupied)\n", info.resolution_m,
              info.leaf_count, info.occupied_leaf_count);
  std::printf("  bounds             x [%.3f, %.3f]  y [%.3f, %.3f]  z [%.3f, %.3f] m\n",
              info.min_W.x(), info.max_W.x(), info.min_W.y(), info.max_W.y(), info.min_W.z(),
              info.max_W.z());
  std::printf("  foothold grid      %d x %d cells of %.4f m\n", map.geometry().nx,
              map.geometry().ny, map.geometry().cell_m);
  std::printf("  surface heights    [%.3f, %.3f] m\n", range[0], range[1]);
  std::printf("  valid footholds    %.1f %%", 100.0 * map.valid_fraction());
  std::printf("  (");
  for (std::size_t k = 1; k < reasons.size(); ++k)
    std::printf("%s%s %.1f %%", k == 1 ? "" : ", ", std::string(foothold_reason_names()[k]).c_str(),
                100.0 * reasons[k] / static_cast<double>(map.cells().size()));
  std::printf(")\n");
}

void write_cells_csv(const std::string& path, const FootholdMap& map) {
  std::string out =
      "x,y,height,normal_x,normal_y,normal_z,slope,roughness,edge_distance,valid,reason\n";
  char line[256];
  const GridGeometry& g = map.geometry();
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const FootholdCell& c = map.cell(i, j);
      const Eigen::Vector2d p = g.centre_W(i, j);
      if (std::isnan(c.height_m)) {
        std::snprintf(line, sizeof line, "%.4f,%.4f,,,,,,,,0,%s\n", p.x(), p.y(),
                      std::string(to_string(c.reason)).c_str());
      } else {
        std::snprintf(line, sizeof line, "%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.5f,%.4f,%d,%s\n",
                      p.x(), p.y(), c.height_m, c.normal_x, c.normal_y, c.normal_z, c.slope_rad,
                      c.roughness_m, c.edge_distance_m, c.valid() ? 1 : 0,
                      std::string(to_string(c.reason)).c_str());
      }
      out += line;
    }
  }
  io::write_file_atomic(path, out);
}

int gen(std::span<char* const> argv) {
  std::vector<OptionSpec> specs{
      {"kind", "K", join_names(terrain::terrain_kind_names()), "flat",
       one_of([](const std::string& n) { (void)terrain::terrain_kind_from_string(n); })},
      {"difficulty", "D", "0 (easiest) to 1 (hardest)", "0.3", number(0.0, 1.0)},
      {"seed", "S", "random seed", "1", seed_values()},
      {"length", "M", "length along x [m]", "6", number(0.1, 1000.0)},
      {"width", "M", "width along y [m]", "2", number(0.1, 1000.0)},
      {"resolution", "M", "cell and voxel size [m]", "0.02", number(1e-3, 1.0)},
      {"scale", "F", "multiplies every feature length and height (2 for the medium robot)", "1",
       number(0.1, 10.0)},
      {"end-pad", "M", "flat ground after the feature [m]; 0: 0.5 x scale", "0",
       number(0.0, 1000.0)},
      {"step-height", "M",
       "risers, wall: rise; platforms: height change; cinder_blocks: layer [m]; 0: from D", "0",
       number(0.0, 1.0)},
      {"gap", "M", "platforms, wide_gap: gap width [m]; 0: from D", "0", number(0.0, 1000.0)},
      {"corridor-width", "M", "corridor: free width [m]; 0: from D", "0", number(0.0, 1000.0)},
      {"out", "FILE", "write the terrain here (.bt or .ot)", ""},
      {"png", "FILE", "also draw its footholds here (PNG)", ""},
  };
  Args a("footfall terrain gen --kind K --difficulty D --seed S --out F.bt",
         "Generates a seeded terrain along +x: a flat start pad, the feature, an end pad.",
         std::move(specs));
  a.parse(argv);
  if (a.help_requested()) {
    std::cout << a.help();
    return 0;
  }
  if (!a.given("out")) throw Error("footfall terrain gen needs --out FILE.bt");
  require_octree_name(a.str("out"));
  terrain::GeneratorOptions o;
  o.kind = terrain::terrain_kind_from_string(a.str("kind"));
  o.difficulty = a.number("difficulty");
  o.seed = a.seed("seed");
  o.length_m = a.number("length");
  o.width_m = a.number("width");
  o.cell_m = a.number("resolution");
  o.scale = a.number("scale");
  o.end_pad_m = a.number("end-pad");
  o.step_height_m = a.number("step-height");
  o.gap_m = a.number("gap");
  o.corridor_width_m = a.number("corridor-width");
  const HeightGrid heights = terrain::generate_heights(o);
  const terrain::Terrain t = terrain::Terrain::from_heights(heights);
  t.save(a.str("out"));
  std::printf("%s: %s at difficulty %.2f, seed %llu, %.1f x %.1f m at %.3f m\n",
              a.str("out").c_str(), std::string(to_string(o.kind)).c_str(), o.difficulty,
              static_cast<unsigned long long>(o.seed), o.length_m, o.width_m, o.cell_m);
  if (a.given("png")) write_picture(FootholdMap::from_heights(heights), a.str("png"));
  return 0;
}

int import(std::span<char* const> argv) {
  std::vector<OptionSpec> specs{
      {"heightmap", "FILE", "a PGM (8- or 16-bit) or CSV (metres) heightmap", ""},
      {"ihmc", "FILE", "an IHMC footstep-planner height map (JSON)", ""},
      // Any finite number: the reader names a bad cell size or scale with the file.
      {"cell", "M", "heightmap: metres per pixel or CSV entry", "", number(-1e9, 1e9)},
      {"z-scale", "S", "PGM: height = grey / max grey x S [m]", "1", number(-1e9, 1e9)},
      {"origin", "X,Y", "heightmap: world position of the grid's min corner [m]", "0,0"},
      {"end-pad", "M", "flat ground after the feature [m]; 0: 0.5 x scale", "0"},
      {"step-height", "M",
       "risers, wall: rise; platforms: height change; cinder_blocks: layer [m]; 0: from D", "0"},
      {"gap", "M", "platforms, wide_gap: gap width [m]; 0: from D", "0"},
      {"corridor-width", "M", "corridor: free width [m]; 0: from D", "0"},
      {"out", "FILE", "write the terrain here (.bt or .ot)", ""},
      {"png", "FILE", "also draw its footholds here (PNG)", ""},
  };
  Args a(
      "footfall terrain import (--heightmap F --cell M [--z-scale S] [--origin X,Y] | --ihmc "
      "F.json) --out T.bt",
      "Voxelises a heightmap into an OctoMap terrain file.", std::move(specs));
  a.excludes("ihmc", {"cell", "z-scale", "origin"}, "does not apply to --ihmc");
  a.parse(argv);
  if (a.help_requested()) {
    std::cout << a.help();
    return 0;
  }
  if (a.given("heightmap") == a.given("ihmc"))
    throw Error("footfall terrain import needs exactly one of --heightmap FILE or --ihmc FILE");
  if (!a.given("out")) throw Error("footfall terrain import needs --out FILE.bt");
  require_octree_name(a.str("out"));
  HeightGrid heights;
  if (a.given("ihmc")) {
    heights = terrain::read_ihmc_heightmap(a.str("ihmc"));
  } else {
    if (!a.given("cell")) throw Error("footfall terrain import --heightmap needs --cell M");
    terrain::HeightmapImport im;
    im.cell_m = a.number("cell");
    im.z_scale_m = a.number("z-scale");
    const auto origin = number_list(a, "origin", 2);
    im.origin_W = {origin[0], origin[1]};
    heights = terrain::read_heightmap(a.str("heightmap"), im);
  }
  const terrain::Terrain t = terrain::Terrain::from_heights(heights);
  t.save(a.str("out"));
  std::printf("%s: %d x %d cells of %.3f m\n", a.str("out").c_str(), heights.geometry.nx,
              heights.geometry.ny, heights.geometry.cell_m);
  if (a.given("png")) write_picture(FootholdMap::from_heights(heights), a.str("png"));
  return 0;
}

/// Runs `f`, putting `file` in front of a sampling error's message (the
/// sampler does not know which file its octree came from).
template <typename F>
auto naming_file(const std::string& file, F f) {
  try {
    return f();
  } catch (const Error& e) {
    throw Error("terrain " + quote_name(file) + ": " + e.what());
  }
}

int info(std::span<char* const> argv) {
  std::vector<OptionSpec> specs = sample_option_specs("the octree's resolution");
  specs.push_back({"json", "", "print JSON instead of text", ""});
  Args a("footfall terrain info FILE [--json]",
         "Summarises a terrain file and the footholds it samples into.", std::move(specs));
  a.positional("FILE", false);
  a.parse(argv);
  if (a.help_requested()) {
    std::cout << a.help();
    return 0;
  }
  const std::string file = terrain_file(a, "info");
  const terrain::Terrain t = load_terrain_file(file);
  const FootholdMap map = naming_file(file, [&] { return t.sample(sample_options(a, 0.0)); });
  print_info(file, t, map, a.flag("json"));
  return 0;
}

int sample(std::span<char* const> argv) {
  std::vector<OptionSpec> specs = sample_option_specs("the octree's resolution");
  specs.push_back(
      {"out", "FILE", "a .csv table of cells, a .pgm 16-bit height image or a .png picture", ""});
  specs.push_back({"png", "FILE", "also draw the footholds here (PNG)", ""});
  Args a("footfall terrain sample FILE --out OUT(.csv|.pgm|.png)",
         "Samples a terrain into its foothold grid and writes it out.", std::move(specs));
  a.positional("FILE", false);
  a.parse(argv);
  if (a.help_requested()) {
    std::cout << a.help();
    return 0;
  }
  const std::string file = terrain_file(a, "sample");
  if (!a.given("out") && !a.given("png")) throw Error("footfall terrain sample needs --out FILE");
  const std::string out = a.str("out");
  if (!out.empty() && !out.ends_with(".csv") && !out.ends_with(".pgm") && !out.ends_with(".png"))
    throw Error("option '--out': '" + out + "' must end in .csv, .pgm or .png");
  const terrain::Terrain t = load_terrain_file(file);
  const terrain::SampleOptions so = sample_options(a, 0.0);
  const HeightGrid heights = naming_file(file, [&] { return t.heights(so); });
  const FootholdMap map = FootholdMap::from_heights(heights, so.foothold, file);
  if (out.ends_with(".csv")) write_cells_csv(out, map);
  if (out.ends_with(".pgm")) {
    const Eigen::Vector2d range = terrain::write_pgm_heightmap(out, heights);
    std::printf("%s: grey 0..65535 spans heights %.4f..%.4f m (0 also marks no support)\n",
                out.c_str(), range[0], range[1]);
  }
  if (out.ends_with(".png")) write_picture(map, out);
  if (a.given("png")) write_picture(map, a.str("png"));
  std::printf("%s: %d x %d cells of %.4f m, %.1f %% valid\n", file.c_str(), map.geometry().nx,
              map.geometry().ny, map.geometry().cell_m, 100.0 * map.valid_fraction());
  return 0;
}

}  // namespace

int terrain_command(std::span<char* const> argv) {
  if (argv.empty()) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  const std::string sub = argv[0];
  const auto rest = argv.subspan(1);
  if (sub == "--help" || sub == "-h") {
    std::cout << kUsage;
    return 0;
  }
  if (sub == "gen") return gen(rest);
  if (sub == "import") return import(rest);
  if (sub == "info") return info(rest);
  if (sub == "sample") return sample(rest);
  throw Error("unknown terrain command '" + sub + "' (expected gen, import, info or sample)");
}

}  // namespace footfall::cli
