#pragma once
/// @file
/// Reading OctoMap files (.bt, .ot) into a summary, with damaged files
/// refused rather than half-loaded. OctoMap itself stays in the .cpp.

#include <Eigen/Core>
#include <cstddef>
#include <string>

namespace footfall::terrain {

/// What an octree file holds.
struct OctreeInfo {
  double resolution_m{0.0};            ///< edge of the smallest voxel [m]
  std::size_t leaf_count{0};           ///< leaves, free and occupied
  std::size_t occupied_leaf_count{0};  ///< leaves that are occupied
  Eigen::Vector3d min_W{
      Eigen::Vector3d::Zero()};  ///< bounding box's lower corner [m]; 0 for an empty tree
  Eigen::Vector3d max_W{
      Eigen::Vector3d::Zero()};  ///< bounding box's upper corner [m]; 0 for an empty tree
};

/// Reads a binary (.bt) or full (.ot) OctoMap file and summarises it.
/// @throws Error naming the file when it is missing, empty, not an octree,
/// not an occupancy octree, truncated or otherwise unreadable.
[[nodiscard]] OctreeInfo read_octree_info(const std::string& path);

/// The OctoMap version footfall::terrain was built against.
[[nodiscard]] std::string octomap_version();

}  // namespace footfall::terrain
