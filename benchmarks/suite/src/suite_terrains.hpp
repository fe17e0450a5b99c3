#pragma once
// Reading a suite's terrain entries and their start–goal pairs (private to
// the suite parser).

#include <string>
#include <vector>

#include "suite_fields.hpp"

namespace footfall::bench::manifest {

/// The pairs of one terrain entry (suite_pairs.cpp): "given" (from its
/// manifest entry), a list, or a seeded random rule.
[[nodiscard]] std::vector<StartGoal> pairs_of(const Where& where, const json& j,
                                              const std::string& field, std::size_t terrain_index,
                                              const std::vector<StartGoal>& given);

/// Appends the terrains of the suite's "terrains" array to `suite.terrains`
/// (suite_terrains.cpp): generated, from a terrain manifest or from a file.
/// `suite.grid` must be read already; `default_robot` is the suite's robot.
void read_terrains(const Where& where, const json& terrains, const std::string& base_dir,
                   const std::string& default_robot, Suite& suite);

}  // namespace footfall::bench::manifest
