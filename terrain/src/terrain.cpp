// The one translation unit that includes OctoMap.
#include "footfall/terrain/terrain.hpp"

#include <fcntl.h>
#include <octomap/AbstractOcTree.h>
#include <octomap/OcTree.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>
#include <vector>

#include "column_heights.hpp"
#include "footfall/error.hpp"
#include "footfall/io/atomic_file.hpp"
#include "footfall/terrain/heightmap.hpp"
#include "octree_checks.hpp"

namespace footfall::terrain {

namespace {

using detail::check_binary_octree;
using detail::check_full_octree;
using detail::check_resolution;
using detail::header_resolution;
using detail::read_header;

constexpr double kBytesPerVoxel = 100.0;  // OcTreeNode plus its share of inner nodes, measured

/// OctoMap reports progress and problems on stderr, with fprintf and
/// std::cerr ("Reading binary octree type OcTree", " done.", "Tree size
/// mismatch"), and has no switch for it. While an OctomapOutput is alive,
/// file descriptor 2 points at a temporary file instead: what OctoMap writes
/// is kept for footfall's error messages and never reaches the host's stderr.
/// stderr belongs to the whole process, so one is alive at a time, around one
/// OctoMap read or write (milliseconds); anything another thread writes to
/// stderr meanwhile is caught too. With FOOTFALL_VERBOSE set it does nothing.
class OctomapOutput {
 public:
  OctomapOutput() : lock_(mutex()) {
    if (std::getenv("FOOTFALL_VERBOSE") != nullptr) return;
    capture_ = std::tmpfile();
    if (capture_ == nullptr) capture_ = std::fopen("/dev/null", "w");
    if (capture_ == nullptr) return;
    std::fflush(stderr);
    saved_ = ::fcntl(2, F_DUPFD_CLOEXEC, 3);
    if (saved_ >= 0 && ::dup2(::fileno(capture_), 2) < 0) {
      ::close(saved_);
      saved_ = -1;
    }
  }
  ~OctomapOutput() {
    if (saved_ >= 0) {
      std::fflush(stderr);
      ::dup2(saved_, 2);
      ::close(saved_);
    }
    if (capture_ != nullptr) std::fclose(capture_);
  }
  OctomapOutput(const OctomapOutput&) = delete;
  OctomapOutput& operator=(const OctomapOutput&) = delete;

  /// " (OctoMap: <its ERROR and WARNING lines>)", or "" when it reported none.
  std::string note() const {
    if (saved_ < 0) return {};
    std::fflush(stderr);
    std::string text(kMaxMessageBytes, '\0');
    const ssize_t n = ::pread(::fileno(capture_), text.data(), text.size(), 0);
    text.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
    std::istringstream lines(text);
    std::string problems;
    for (std::string line; std::getline(lines, line);)
      if (line.starts_with("ERROR") || line.starts_with("WARNING")) {
        if (!problems.empty()) problems += "; ";
        problems += line;
      }
    return problems.empty() ? std::string() : " (OctoMap: " + printable(problems) + ")";
  }

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::scoped_lock<std::mutex> lock_;
  std::FILE* capture_{nullptr};
  int saved_{-1};
};

std::unique_ptr<octomap::OcTree> read_binary_tree(const std::string& path,
                                                  const std::string& bytes) {
  std::size_t pos = 0;
  const auto header =
      read_header(path, bytes, "# Octomap OcTree binary file", pos, "binary octree (.bt)");
  // The id is OctoMap's to judge: a ColorOcTree's .bt has the same binary stream.
  header_resolution(path, header);
  check_binary_octree(path, bytes, pos);
  auto tree = std::make_unique<octomap::OcTree>(0.1);
  std::istringstream in(bytes, std::ios::binary);
  // readBinary reports damage with `false` but may leave the tree half
  // filled: the tree is discarded then, never returned.
  const OctomapOutput octomap;
  if (!tree->readBinary(in))
    throw Error("octree file " + quote_name(path) +
                ": not a readable binary octree (.bt): bad header, truncated or damaged data" +
                octomap.note());
  return tree;
}

std::unique_ptr<octomap::OcTree> read_full_tree(const std::string& path, const std::string& bytes) {
  std::size_t pos = 0;
  header_resolution(path, read_header(path, bytes, "# Octomap OcTree file", pos, "octree (.ot)"));
  check_full_octree(path, bytes);
  std::istringstream in(bytes, std::ios::binary);
  const OctomapOutput octomap;
  std::unique_ptr<octomap::AbstractOcTree> abstract(octomap::AbstractOcTree::read(in));
  if (!abstract)
    throw Error("octree file " + quote_name(path) + ": not a readable octree (.ot)" +
                octomap.note());
  auto* occupancy = dynamic_cast<octomap::OcTree*>(abstract.get());
  if (occupancy == nullptr)
    throw Error("octree file " + quote_name(path) + ": holds a " +
                quote_name(abstract->getTreeType()) + ", not an occupancy OcTree");
  abstract.release();
  return std::unique_ptr<octomap::OcTree>(occupancy);
}

std::unique_ptr<octomap::OcTree> read_tree(const std::string& path) {
  const bool bt = path.ends_with(".bt");
  if (!bt && !path.ends_with(".ot"))
    throw Error("octree file " + quote_name(path) + ": unknown extension (expected .bt or .ot)");
  const std::string bytes = io::read_file(path, "octree file");
  if (bytes.empty()) throw Error("octree file " + quote_name(path) + ": file is empty");
  std::unique_ptr<octomap::OcTree> tree =
      bt ? read_binary_tree(path, bytes) : read_full_tree(path, bytes);
  if (tree->getNumLeafNodes() == 0)
    throw Error("octree file " + quote_name(path) + ": the octree is empty");
  check_resolution(path, tree->getResolution());
  return tree;
}

}  // namespace

struct Terrain::Impl {
  std::unique_ptr<octomap::OcTree> tree;
};

Terrain::Terrain() : impl_(std::make_unique<Impl>()) {
  impl_->tree = std::make_unique<octomap::OcTree>(0.1);
}
Terrain::~Terrain() = default;
Terrain::Terrain(Terrain&&) noexcept = default;
Terrain& Terrain::operator=(Terrain&&) noexcept = default;

void SampleOptions::validate() const {
  if (!(cell_m >= 0.0) || !std::isfinite(cell_m))
    throw Error("sample options: cell_m must be 0 (the octree's resolution) or positive, got " +
                std::to_string(cell_m));
  if (!(ceiling_clearance_m > 0.0) || !std::isfinite(ceiling_clearance_m))
    throw Error("sample options: ceiling_clearance_m must be positive and finite, got " +
                std::to_string(ceiling_clearance_m));
  if (std::isnan(max_surface_z_m)) throw Error("sample options: max_surface_z_m is NaN");
  if (!min_W.allFinite() || !max_W.allFinite())
    throw Error("sample options: the sampling window is not finite");
  foothold.validate();
}

Terrain Terrain::load_any(const std::string& path) {
  if (path.ends_with(".json")) return from_heights(read_ihmc_heightmap(path));
  return load(path);
}

Terrain Terrain::load(const std::string& path) {
  Terrain t;
  t.impl_->tree = read_tree(path);
  return t;
}

namespace {

/// Voxelises one height grid into `tree` (whose resolution is the grid's cell).
void add_layer(octomap::OcTree& tree, const HeightGrid& g, const BuildOptions& options) {
  const double res = g.geometry.cell_m;
  // Keys by integer arithmetic from one corner: accumulating coordinates in
  // floating point skips and doubles voxels (api-crib §3).
  const Eigen::Vector2d c0 = g.geometry.centre_W(0, 0);
  const Eigen::Vector2d c1 = g.geometry.centre_W(g.geometry.nx - 1, g.geometry.ny - 1);
  octomap::OcTreeKey k0, k1;
  if (!tree.coordToKeyChecked(c0.x(), c0.y(), 0.0, k0) ||
      !tree.coordToKeyChecked(c1.x(), c1.y(), 0.0, k1))
    throw Error("height grid: extends beyond the octree's addressable range at " +
                std::to_string(res) + " m voxels");
  for (int j = 0; j < g.geometry.ny; ++j) {
    for (int i = 0; i < g.geometry.nx; ++i) {
      const float h = g.at(i, j);
      if (std::isnan(h)) continue;
      octomap::OcTreeKey top;
      // The voxel holding h − res/2: its top face is within res/2 of h.
      if (!tree.coordToKeyChecked(c0.x(), c0.y(), h - 0.5 * res, top))
        throw Error("height grid: height " + std::to_string(h) + " m is out of the octree's range");
      for (int f = 0; f < options.fill_voxels; ++f) {
        const octomap::OcTreeKey k(static_cast<octomap::key_type>(k0[0] + i),
                                   static_cast<octomap::key_type>(k0[1] + j),
                                   static_cast<octomap::key_type>(top[2] - f));
        tree.updateNode(k, true, /*lazy_eval=*/true);
      }
    }
  }
}

}  // namespace

Terrain Terrain::from_heights(const HeightGrid& g, const BuildOptions& options) {
  return from_layers({g}, options);
}

Terrain Terrain::from_layers(const std::vector<HeightGrid>& layers, const BuildOptions& options) {
  if (layers.empty()) throw Error("terrain build: no height grids given");
  if (options.fill_voxels < 1)
    throw Error("terrain build options: fill_voxels must be at least 1, got " +
                std::to_string(options.fill_voxels));
  std::size_t supported = 0;
  for (const HeightGrid& g : layers) {
    g.validate("height grid");
    if (g.geometry.cell_m != layers.front().geometry.cell_m)
      throw Error("terrain build: height grids have different cell sizes (" +
                  std::to_string(g.geometry.cell_m) + " and " +
                  std::to_string(layers.front().geometry.cell_m) + " m)");
    supported += static_cast<std::size_t>(std::count_if(g.height_m.begin(), g.height_m.end(),
                                                        [](float h) { return !std::isnan(h); }));
  }
  const double need = static_cast<double>(supported) * options.fill_voxels * kBytesPerVoxel;
  if (need > static_cast<double>(options.max_bytes))
    throw Error("height grid: its octree needs about " +
                std::to_string(static_cast<long long>(need)) + " bytes, over the limit of " +
                std::to_string(options.max_bytes) + " bytes");
  Terrain t;
  t.impl_->tree = std::make_unique<octomap::OcTree>(layers.front().geometry.cell_m);
  for (const HeightGrid& g : layers) add_layer(*t.impl_->tree, g, options);
  t.impl_->tree->updateInnerOccupancy();
  t.impl_->tree->prune();
  return t;
}

void Terrain::save(const std::string& path) const {
  const bool bt = path.ends_with(".bt");
  if (!bt && !path.ends_with(".ot"))
    throw Error("terrain file " + quote_name(path) + ": unknown extension (expected .bt or .ot)");
  std::ostringstream out(std::ios::binary);
  {
    const OctomapOutput octomap;
    if (!(bt ? impl_->tree->writeBinaryConst(out) : impl_->tree->write(out)))
      throw Error("terrain file " + quote_name(path) + ": the octree could not be serialised" +
                  octomap.note());
  }
  io::write_file_atomic(path, out.str());
}

OctreeInfo Terrain::info() const {
  const octomap::OcTree& tree = *impl_->tree;
  OctreeInfo info;
  info.resolution_m = tree.getResolution();
  info.leaf_count = tree.getNumLeafNodes();
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it)
    if (tree.isNodeOccupied(*it)) ++info.occupied_leaf_count;
  double x0 = 0, y0 = 0, z0 = 0, x1 = 0, y1 = 0, z1 = 0;
  if (info.leaf_count > 0) {
    tree.getMetricMin(x0, y0, z0);
    tree.getMetricMax(x1, y1, z1);
  }
  info.min_W = {x0, y0, z0};
  info.max_W = {x1, y1, z1};
  return info;
}

double Terrain::resolution_m() const { return impl_->tree->getResolution(); }

HeightGrid Terrain::heights(const SampleOptions& options) const {
  options.validate();
  const octomap::OcTree& tree = *impl_->tree;
  if (tree.getNumLeafNodes() == 0) throw Error("terrain: the octree is empty");
  const double res = tree.getResolution();
  Eigen::Vector2d lo = options.min_W, hi = options.max_W;
  if (!(lo.x() < hi.x() && lo.y() < hi.y())) {  // no window: the whole octree
    double x0, y0, z0, x1, y1, z1;
    tree.getMetricMin(x0, y0, z0);
    tree.getMetricMax(x1, y1, z1);
    lo = {x0, y0};
    hi = {x1, y1};
  }
  HeightGrid g;
  g.geometry = detail::sample_geometry(lo, hi, options.cell_m > 0.0 ? options.cell_m : res);
  check_foothold_budget(g.geometry, options.foothold, "terrain sample");
  // Every occupied leaf becomes a z-span in each column whose centre it covers
  // (or in the one column holding it, when a leaf is smaller than a cell).
  std::vector<detail::Span> spans;
  spans.reserve(tree.getNumLeafNodes());
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const octomap::point3d p = it.getCoordinate();
    detail::add_leaf_spans(spans, {p.x(), p.y(), p.z()}, it.getSize(), g.geometry);
  }
  detail::fill_surface_heights(spans, res, options, g);
  return g;
}

FootholdMap Terrain::sample(const SampleOptions& options) const {
  // Heights read from voxels are quantised to the octree's resolution: the
  // roughness and edge limits allow for that (FootholdOptions).
  FootholdOptions foothold = options.foothold;
  if (foothold.height_resolution_m == 0.0) foothold.height_resolution_m = resolution_m();
  return FootholdMap::from_heights(heights(options), foothold, "terrain sample");
}

OctreeInfo read_octree_info(const std::string& path) { return Terrain::load(path).info(); }

std::string octomap_version() {
  std::ostringstream out;
  out << "OctoMap " << FOOTFALL_OCTOMAP_VERSION;
  return out.str();
}

}  // namespace footfall::terrain
