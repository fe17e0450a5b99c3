#pragma once
/// @file
/// Every public header of footfall, for a program that links footfall::footfall.
/// A program that links one component includes that component's headers instead
/// (footfall::planners: "footfall/planners/...", with footfall::core's).

// footfall::core
#include "footfall/error.hpp"
#include "footfall/io/image.hpp"
#include "footfall/learning/feature_scaling.hpp"
#include "footfall/learning/features.hpp"
#include "footfall/learning/policy.hpp"
#include "footfall/learning/report_experiment.hpp"
#include "footfall/learning/reward.hpp"
#include "footfall/learning/scorer.hpp"
#include "footfall/learning/state.hpp"
#include "footfall/learning/step_model.hpp"
#include "footfall/learning/td0.hpp"
#include "footfall/learning/trainer.hpp"
#include "footfall/learning/value_function.hpp"
#include "footfall/learning/walker.hpp"
#include "footfall/learning/weights_io.hpp"
#include "footfall/model/action_grid.hpp"
#include "footfall/model/foothold_map.hpp"
#include "footfall/model/foothold_presets.hpp"
#include "footfall/model/leg.hpp"
#include "footfall/model/leg_kinematics.hpp"
#include "footfall/model/level_areas.hpp"
#include "footfall/model/reference_path.hpp"
#include "footfall/model/rng.hpp"
#include "footfall/model/robot_model.hpp"
#include "footfall/model/stance.hpp"
#include "footfall/stability/com_refine.hpp"
#include "footfall/stability/com_rule.hpp"
#include "footfall/stability/smooth_problem.hpp"
#include "footfall/stability/support_polygon.hpp"
#include "footfall/stability/support_triangle.hpp"
#include "footfall/versions.hpp"

// footfall::terrain
#include "footfall/terrain/generators.hpp"
#include "footfall/terrain/heightmap.hpp"
#include "footfall/terrain/octree_file.hpp"
#include "footfall/terrain/terrain.hpp"

// footfall::planners
#include "footfall/planners/body_feasibility.hpp"
#include "footfall/planners/body_path.hpp"
#include "footfall/planners/connectivity.hpp"
#include "footfall/planners/footstep_planner.hpp"
#include "footfall/planners/footstep_search.hpp"
#include "footfall/planners/ompl_info.hpp"
#include "footfall/planners/plan_drawing.hpp"
#include "footfall/planners/plan_export.hpp"
#include "footfall/planners/plan_io.hpp"
#include "footfall/planners/plan_request.hpp"
#include "footfall/planners/plan_status.hpp"
#include "footfall/planners/traversability.hpp"

// footfall::bench
#include "footfall/bench/outputs.hpp"
#include "footfall/bench/stats.hpp"
#include "footfall/bench/suite.hpp"

// footfall::experiments
#include "footfall/experiments/generated_map.hpp"
#include "footfall/experiments/navigation_training.hpp"
#include "footfall/experiments/terrain_walks.hpp"
