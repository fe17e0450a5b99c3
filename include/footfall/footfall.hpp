#pragma once
/// @file
/// Every public header of footfall, for a program that links footfall::footfall.
/// A program that links one component includes that component's headers instead
/// (footfall::planners: "footfall/planners/...", with footfall::core's).

/// @mainpage footfall
///
/// footfall plans the footholds of a quadruped crawling over uneven terrain:
/// a body path from start to goal, then one foot placement after another
/// along it, each ranked by a scorer and kept only where the robot stays
/// statically stable. This reference covers the installed C++ headers; the
/// guides beside it (docs/*.md) say why things are as they are.
///
/// The components, each a CMake target of the package `footfall`:
///
/// - **footfall::core** (`footfall/model`, `footfall/stability`,
///   `footfall/learning`): the robot and its legs (footfall::RobotModel,
///   footfall::LegReach), the foothold grid (footfall::FootholdMap), support
///   triangles and the COM rules, and the step model with its TD(0)-learned
///   value (footfall::StepModel, footfall::train_td0()). The scorers that rank
///   steps derive from footfall::Scorer; footfall::make_scorer() builds one by
///   name.
/// - **footfall::terrain** (`footfall/terrain`): occupancy octrees
///   (footfall::terrain::Terrain) read from OctoMap files or built from
///   height grids, generated test terrains (footfall::terrain::generate_heights()),
///   and their sampling into a FootholdMap.
/// - **footfall::planners** (`footfall/planners`): footfall::planners::FootstepPlanner
///   answers a footfall::planners::PlanRequest with a footfall::planners::PlanResult,
///   over the body feasibility map (footfall::planners::BodyFeasibilityMap) and
///   an OMPL body path (footfall::planners::BodyPathPrior); plans are written
///   as JSON, CSV and pictures.
/// - **footfall::bench** (`footfall/bench`): benchmark suites
///   (footfall::bench::load_suite()) run by footfall::bench::run_suite() into rows,
///   summaries and plots.
/// - **footfall::experiments** (`footfall/experiments`): the training and
///   walking experiments behind the command line's presets
///   (footfall::experiments::train_navigation(),
///   footfall::experiments::run_terrain_walks()).
///
/// Errors are reported by throwing footfall::Error, whose message names the
/// input and the field at fault; footfall::planners::FootstepPlanner::plan() never throws for a
/// bad request. Units are SI and in brackets in the comments ([m], [rad],
/// [s]); `_W` marks a quantity in the world frame.
///
/// A program that links footfall::footfall includes `footfall/footfall.hpp`.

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
