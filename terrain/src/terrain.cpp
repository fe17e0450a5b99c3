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

#include "footfall/error.hpp"
#include "footfall/io/atomic_file.hpp"
#include "footfall/terrain/heightmap.hpp"

namespace footfall::terrain {

namespace {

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

/// Checks a full (.ot) file's structure before OctoMap reads it. OctoMap's
/// reader recurses once per child bit and does not check the stream: a
/// truncated or garbled file makes it read uninitialised child bits and
/// recurse until the stack overflows (found by the ASan run). Here the node
/// stream is walked without recursion: every node is a 4-byte log-odds value
/// and a child-bit byte, no deeper than the tree's 16 levels, and the count
/// must match the header's `size`.
void check_full_octree(const std::string& path, const std::string& bytes) {
  const auto bad = [&](const std::string& what) {
    throw Error("octree file " + quote_name(path) + ": " + what);
  };
  std::size_t pos = 0;
  const auto next_line = [&]() -> std::string_view {
    const std::size_t end = bytes.find('\n', pos);
    if (end == std::string::npos) bad("not a readable octree (.ot): the header has no 'data' line");
    std::string_view line(bytes.data() + pos, end - pos);
    pos = end + 1;
    return line;
  };
  if (next_line().rfind("# Octomap OcTree file", 0) != 0)
    bad("not a readable octree (.ot): wrong first line");
  std::string id;
  long long size = -1;
  for (std::string_view line = next_line(); line != "data"; line = next_line()) {
    if (line.rfind("id ", 0) == 0) id = std::string(line.substr(3));
    if (line.rfind("size ", 0) == 0) {
      const std::string v(line.substr(5));
      char* end = nullptr;
      size = std::strtoll(v.c_str(), &end, 10);
      if (end == v.c_str() || *end != '\0' || size < 0)
        bad("not a readable octree (.ot): bad size");
    }
  }
  if (id != "OcTree")
    bad("holds a " + (id.empty() ? std::string("tree without an id") : printable(id)) +
        ", not an occupancy OcTree");
  constexpr int kMaxDepth = 16;  // OcTree's tree_depth
  constexpr std::size_t kNodeBytes = sizeof(float) + 1;
  std::vector<std::pair<int, unsigned>> stack;  // (depth, child bits still to visit)
  long long nodes = 0;
  int depth = 0;
  while (true) {
    if (bytes.size() - pos < kNodeBytes)
      bad("truncated or damaged octree data (.ot): the node stream ends early");
    const auto bits = static_cast<unsigned char>(bytes[pos + sizeof(float)]);
    pos += kNodeBytes;
    if (++nodes > size) bad("truncated or damaged octree data (.ot): more nodes than 'size'");
    if (bits != 0) {
      if (depth >= kMaxDepth) bad("truncated or damaged octree data (.ot): a leaf with children");
      stack.emplace_back(depth, bits);
    }
    // The next node is the first child still to visit, depth-first.
    while (!stack.empty() && stack.back().second == 0) stack.pop_back();
    if (stack.empty()) break;
    unsigned& rest = stack.back().second;
    rest &= rest - 1;  // that child is visited next
    depth = stack.back().first + 1;
  }
  if (nodes != size)
    bad("truncated or damaged octree data (.ot): " + std::to_string(nodes) +
        " nodes, the header says " + std::to_string(size));
}

/// Refuses a resolution outside [kMinResolutionM, kMaxResolutionM] before
/// OctoMap builds anything from it: a tiny one makes sampling take days, a
/// huge one overflows the bounds.
void check_resolution(const std::string& path, double res) {
  if (res >= kMinResolutionM && res <= kMaxResolutionM) return;
  std::ostringstream m;
  m << "octree file " << quote_name(path) << ": resolution " << res
    << " m is outside the supported " << kMinResolutionM << ".." << kMaxResolutionM << " m";
  throw Error(m.str());
}

/// The value of the header line `key value` (before the `data` line), read
/// from `bytes`; `pos` ends just after the `data` line. @throws Error when
/// the header has no `data` line or the first line is not `first`.
std::map<std::string, std::string> read_header(const std::string& path, const std::string& bytes,
                                               std::string_view first, std::size_t& pos,
                                               const char* kind) {
  const auto bad = [&](const std::string& what) {
    throw Error("octree file " + quote_name(path) + ": not a readable " + kind + ": " + what);
  };
  std::map<std::string, std::string> fields;
  pos = 0;
  for (int line_no = 0;; ++line_no) {
    const std::size_t end = bytes.find('\n', pos);
    if (end == std::string::npos) bad("bad header, truncated or damaged data");
    std::string_view line(bytes.data() + pos, end - pos);
    pos = end + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line_no == 0 && line.rfind(first, 0) != 0) bad("bad header, wrong first line");
    if (line == "data") return fields;
    const std::size_t space = line.find(' ');
    if (!line.starts_with('#') && space != std::string_view::npos)
      fields[std::string(line.substr(0, space))] = std::string(line.substr(space + 1));
  }
}

/// The resolution a header declares. @throws Error when it is missing, not a
/// number or outside the supported range.
double header_resolution(const std::string& path, const std::map<std::string, std::string>& h) {
  const auto it = h.find("res");
  if (it == h.end()) throw Error("octree file " + quote_name(path) + ": the header has no 'res'");
  char* end = nullptr;
  const double res = std::strtod(it->second.c_str(), &end);
  if (end == it->second.c_str() || *end != '\0')
    throw Error("octree file " + quote_name(path) + ": resolution " + quote_name(it->second) +
                " is not a number");
  check_resolution(path, res);
  return res;
}

/// Checks a binary (.bt) file's node stream before OctoMap reads it, as
/// check_full_octree does for .ot: every node is two bytes of 2-bit child
/// codes (11 = a child with children, read next, depth-first). OctoMap does
/// not notice a stream cut by a byte or two.
void check_binary_octree(const std::string& path, const std::string& bytes, std::size_t pos) {
  const auto bad = [&](const std::string& what) {
    throw Error("octree file " + quote_name(path) +
                ": not a readable binary octree (.bt): truncated or damaged data (" + what + ")");
  };
  constexpr int kMaxDepth = 16;
  std::vector<std::pair<int, unsigned>> stack;  // (depth, inner children still to visit)
  int depth = 0;
  while (true) {
    if (bytes.size() - pos < 2) bad("the node stream ends early");
    const auto lo = static_cast<unsigned char>(bytes[pos]);
    const auto hi = static_cast<unsigned char>(bytes[pos + 1]);
    pos += 2;
    unsigned inner = 0;
    for (unsigned i = 0; i < 4; ++i) {
      if (((lo >> (2 * i)) & 3U) == 3U) inner |= 1U << i;
      if (((hi >> (2 * i)) & 3U) == 3U) inner |= 1U << (i + 4);
    }
    if (inner != 0) {
      if (depth >= kMaxDepth) bad("a leaf with children");
      stack.emplace_back(depth, inner);
    }
    while (!stack.empty() && stack.back().second == 0) stack.pop_back();
    if (stack.empty()) break;
    unsigned& rest = stack.back().second;
    rest &= rest - 1;
    depth = stack.back().first + 1;
  }
}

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

/// Refuses a sampling grid of nx × ny columns over kMaxSampleColumns before
/// any work (and before the counts are converted to int).
void check_sample_size(double nx, double ny, double cell_m) {
  if (nx * ny <= static_cast<double>(kMaxSampleColumns)) return;
  std::ostringstream m;
  m.precision(15);
  m << "terrain sample: a " << nx << " x " << ny << " grid of " << cell_m
    << " m cells is over the limit of " << kMaxSampleColumns << " columns; use a coarser cell";
  throw Error(m.str());
}

/// An occupied z-interval of one grid column.
struct Span {
  std::uint32_t column;
  float z_lo, z_hi;
};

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
  const double cell = options.cell_m > 0.0 ? options.cell_m : res;
  Eigen::Vector2d lo = options.min_W, hi = options.max_W;
  if (!(lo.x() < hi.x() && lo.y() < hi.y())) {
    double x0, y0, z0, x1, y1, z1;
    tree.getMetricMin(x0, y0, z0);
    tree.getMetricMax(x1, y1, z1);
    lo = {x0, y0};
    hi = {x1, y1};
  }
  HeightGrid g;
  g.geometry.cell_m = cell;
  // Aligned with the voxel boundaries, which lie on multiples of the resolution.
  g.geometry.origin_W = {std::floor(lo.x() / cell + 1e-9) * cell,
                         std::floor(lo.y() / cell + 1e-9) * cell};
  const double nx = std::max(1.0, std::ceil((hi.x() - g.geometry.origin_W.x()) / cell - 1e-9));
  const double ny = std::max(1.0, std::ceil((hi.y() - g.geometry.origin_W.y()) / cell - 1e-9));
  check_sample_size(nx, ny, cell);
  g.geometry.nx = static_cast<int>(nx);
  g.geometry.ny = static_cast<int>(ny);
  check_foothold_budget(g.geometry, options.foothold, "terrain sample");
  const GridGeometry& geo = g.geometry;

  // Every occupied leaf becomes a z-span in each column whose centre it covers
  // (or in the one column holding it, when a leaf is smaller than a cell).
  // OctoMap gives leaf centres as floats (about 1e-7 relative error): a
  // column centre on a leaf boundary must not fall between the two leaves.
  constexpr double kEps = 1e-4;  // in cells
  std::vector<Span> spans;
  spans.reserve(tree.getNumLeafNodes());
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const double size = it.getSize();
    const octomap::point3d p = it.getCoordinate();
    const double u = (p.x() - geo.origin_W.x()) / cell, v = (p.y() - geo.origin_W.y()) / cell;
    const double half = 0.5 * size / cell;
    int i0, i1, j0, j1;
    if (size < cell) {
      // Every column the leaf overlaps: a column wider than the voxels may
      // hold no voxel centre of a layer when the two grids do not align.
      i0 = static_cast<int>(std::floor(u - half + kEps));
      i1 = static_cast<int>(std::ceil(u + half - kEps)) - 1;
      j0 = static_cast<int>(std::floor(v - half + kEps));
      j1 = static_cast<int>(std::ceil(v + half - kEps)) - 1;
    } else {
      // A column centre on the boundary of two leaves belongs to both.
      i0 = static_cast<int>(std::ceil(u - half - 0.5 - kEps));
      i1 = static_cast<int>(std::ceil(u + half - 0.5 + kEps)) - 1;
      j0 = static_cast<int>(std::ceil(v - half - 0.5 - kEps));
      j1 = static_cast<int>(std::ceil(v + half - 0.5 + kEps)) - 1;
    }
    i0 = std::max(i0, 0);
    j0 = std::max(j0, 0);
    i1 = std::min(i1, geo.nx - 1);
    j1 = std::min(j1, geo.ny - 1);
    const auto z_lo = static_cast<float>(p.z() - 0.5 * size);
    const auto z_hi = static_cast<float>(p.z() + 0.5 * size);
    if (spans.size() + static_cast<std::size_t>(std::max(0, i1 - i0 + 1)) *
                           static_cast<std::size_t>(std::max(0, j1 - j0 + 1)) >
        kMaxSampleSpans)
      throw Error("terrain sample: the octree's leaves cover over the limit of " +
                  std::to_string(kMaxSampleSpans) + " grid columns in all; use a coarser " +
                  "cell or a smaller window");
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i)
        spans.push_back({static_cast<std::uint32_t>(j * geo.nx + i), z_lo, z_hi});
  }
  std::sort(spans.begin(), spans.end(), [](const Span& a, const Span& b) {
    return a.column != b.column ? a.column < b.column : a.z_lo < b.z_lo;
  });

  g.height_m.assign(geo.cell_count(), std::numeric_limits<float>::quiet_NaN());
  const float touch = static_cast<float>(1e-3 * res);
  std::vector<Span> blocks;  // merged spans of one column, bottom up
  for (std::size_t a = 0; a < spans.size();) {
    std::size_t b = a;
    blocks.clear();
    for (; b < spans.size() && spans[b].column == spans[a].column; ++b) {
      if (!blocks.empty() && spans[b].z_lo <= blocks.back().z_hi + touch)
        blocks.back().z_hi = std::max(blocks.back().z_hi, spans[b].z_hi);
      else
        blocks.push_back(spans[b]);
    }
    // The highest block top under the ceiling limit with enough room above.
    for (std::size_t k = blocks.size(); k-- > 0;) {
      const double top = blocks[k].z_hi;
      if (top > options.max_surface_z_m) continue;
      const double room = k + 1 < blocks.size() ? blocks[k + 1].z_lo - top
                                                : std::numeric_limits<double>::infinity();
      if (room >= options.ceiling_clearance_m) {
        g.height_m[spans[a].column] = static_cast<float>(top);
        break;
      }
    }
    a = b;
  }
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
