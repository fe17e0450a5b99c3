#include "footfall/terrain/octree_file.hpp"

#include <octomap/AbstractOcTree.h>
#include <octomap/OcTree.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "footfall/error.hpp"

namespace footfall::terrain {

namespace {

std::unique_ptr<octomap::OcTree> read_tree(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw Error("octree file '" + path + "': no such file");
  if (std::filesystem::file_size(path, ec) == 0)
    throw Error("octree file '" + path + "': file is empty");
  const bool binary = path.size() >= 3 && path.compare(path.size() - 3, 3, ".bt") == 0;
  if (binary) {
    auto tree = std::make_unique<octomap::OcTree>(0.1);
    // readBinary reports damage with `false` but may leave the tree half
    // filled: the tree is discarded then, never returned.
    if (!tree->readBinary(path))
      throw Error("octree file '" + path +
                  "': not a readable binary octree (.bt): bad header, "
                  "truncated or damaged data");
    return tree;
  }
  std::ifstream in(path, std::ios::binary);
  std::unique_ptr<octomap::AbstractOcTree> abstract(octomap::AbstractOcTree::read(in));
  if (!abstract) throw Error("octree file '" + path + "': not a readable octree (.ot)");
  auto* occupancy = dynamic_cast<octomap::OcTree*>(abstract.get());
  if (occupancy == nullptr)
    throw Error("octree file '" + path + "': holds a " + abstract->getTreeType() +
                ", not an occupancy OcTree");
  abstract.release();
  return std::unique_ptr<octomap::OcTree>(occupancy);
}

}  // namespace

OctreeInfo read_octree_info(const std::string& path) {
  const auto tree = read_tree(path);
  OctreeInfo info;
  info.resolution_m = tree->getResolution();
  info.leaf_count = tree->getNumLeafNodes();
  for (auto it = tree->begin_leafs(); it != tree->end_leafs(); ++it)
    if (tree->isNodeOccupied(*it)) ++info.occupied_leaf_count;
  double x0, y0, z0, x1, y1, z1;
  tree->getMetricMin(x0, y0, z0);
  tree->getMetricMax(x1, y1, z1);
  info.min_W = {x0, y0, z0};
  info.max_W = {x1, y1, z1};
  if (info.leaf_count == 0) throw Error("octree file '" + path + "': the octree is empty");
  return info;
}

std::string octomap_version() {
  std::ostringstream out;
  out << "OctoMap " << FOOTFALL_OCTOMAP_VERSION;
  return out.str();
}

}  // namespace footfall::terrain
