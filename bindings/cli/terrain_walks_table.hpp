#pragma once
// Printing and saving the terrain-kinds experiment (footfall train --preset terrain-kinds).

#include <string>
#include <vector>

#include "footfall/experiments/terrain_walks.hpp"

namespace footfall::cli {

/// The markdown table on stdout: one row per (kind, difficulty), a cell per
/// scorer with passes, goals, the median steps and the falls.
void print_terrain_walks_table(const std::vector<experiments::TerrainWalkCase>& cases,
                               const experiments::TerrainWalkOptions& options, double seconds);
/// Every case as JSON ("footfall.terrain_walks" v1), written atomically.
void write_terrain_walks_json(const std::string& path,
                              const std::vector<experiments::TerrainWalkCase>& cases,
                              const experiments::TerrainWalkOptions& options);

}  // namespace footfall::cli
