#pragma once
/// @file
/// The environment's dynamics (report §3.2.4): place the lifted foot, shift
/// the COM by the rule, move on to the next leg.

#include <Eigen/Core>
#include <memory>
#include <string_view>

#include "footfall/learning/reward.hpp"
#include "footfall/learning/state.hpp"
#include "footfall/model/action_grid.hpp"
#include "footfall/model/foothold_map.hpp"
#include "footfall/model/reference_path.hpp"
#include "footfall/model/robot_model.hpp"
#include "footfall/stability/com_refine.hpp"
#include "footfall/stability/com_rule.hpp"

namespace footfall {

/// Everything that defines the walk's dynamics.
struct StepModelConfig {
  RobotModel robot{};  ///< the legs and body; the default is the "small" preset
  ActionGrid grid{};   ///< the swing foot's candidate targets, one action each
  /// Where the COM moves in each support triangle; the incentre keeps it
  /// furthest from every edge.
  ComRule com_rule{ComRule::kIncentre};
  ComRuleOptions com{};    ///< the `fixed` rule's shift
  RefineOptions refine{};  ///< the `refine` rule's problem and solver settings
  RewardOptions reward{};  ///< the step reward; the defaults are the report's
  /// The crawl 1-4-2-3 is cyclic; it starts at a hind leg (LH, then LF, RH,
  /// RF) so that a forward COM shift, as the `fixed` rule makes, starts inside
  /// the first support triangle. Starting at LF puts a forward-shifted COM
  /// outside it: a fall before the first step.
  Leg first_leg{Leg::kLH};
  /// The ground. Null: a plane at z = 0 where every foothold is valid (the
  /// report's setting). Otherwise each foot's height comes from the map, and
  /// invalid cells, cells off the map and steps higher than the robot's
  /// max_step_height_m are masked. Shared and immutable: many models and
  /// threads may read one map.
  std::shared_ptr<const FootholdMap> terrain{};
  /// A walk is at its goal when the COM's arclength along the path is within
  /// this of the path's end [m].
  double goal_tolerance_m{0.05};
  /// Feet keep to their own side of the body: a left foot's y in the body
  /// frame must be at least min_side_fraction of the half hip width (a right
  /// foot's at most minus it). A turning walk crosses its legs without it.
  /// Off by default: the report's model (and its reproduction) has no such
  /// check; the footstep planner turns it on.
  bool keep_feet_on_their_side{false};
  double min_side_fraction{0.25};  ///< see keep_feet_on_their_side, in [0, 1)
  /// Fill State::q, the joint angles (the seed35 features read them). False:
  /// each leg's inverse kinematics is only checked for a solution, mostly
  /// without trigonometry, and q is left at zero; every other field of every
  /// transition is the same. For scorers that never read joint angles.
  bool joint_angles{true};
};

/// How one action ended.
enum class StepOutcome : std::uint8_t {
  kStable,      ///< the next state is stable
  kFall,        ///< the next state's margin is below −ε (terminal)
  kInfeasible,  ///< the target is out of reach (masked; no next state)
};

/// Why an action was masked (kInfeasible), for diagnostics.
enum class MaskReason : std::uint8_t {
  kNone,              ///< not masked
  kNoFoothold,        ///< the target is off the map or on an invalid foothold
  kStepTooHigh,       ///< |dz| above the robot's max_step_height_m
  kSwingOutOfReach,   ///< the swing leg cannot reach the target from the body before the shift
  kStanceOutOfReach,  ///< no COM position along the shift lets every leg reach its foot
  kFeetCrossSides,    ///< a foot would cross to the other side of the body
};
/// The number of MaskReason values, for per-reason tables.
inline constexpr int kMaskReasonCount = 6;
/// The reason's name, for diagnostics ("step_too_high").
std::string_view to_string(MaskReason reason);

/// The result of one action.
struct Transition {
  State next{};  ///< the afterstate; not meaningful when outcome is kInfeasible
  /// step_reward() of the afterstate (its margin, or the fall reward, plus
  /// the direction terms), plus the progress reward, minus the step cost.
  double reward{0.0};
  StepOutcome outcome{StepOutcome::kInfeasible};  ///< stable, fall or masked
  MaskReason masked_by{MaskReason::kNone};        ///< why, when outcome is kInfeasible
  bool com_fell_back{false};     ///< the rule's target was out of reach; a nearer point was used
  bool refine_fell_back{false};  ///< `refine` kept a warm-start point, not the solver's
  int action{-1};                ///< the action's index in the grid; −1 for the start
};

/// How much work a step does for the `refine` rule.
enum class StepPass : std::uint8_t {
  kFull,    ///< the rule as named (NLopt for `refine`)
  kScreen,  ///< a cheap stand-in for ranking: `refine` uses the incentre target
};

/// The step transition, on flat ground or on a foothold map. Const and reentrant.
class StepModel {
 public:
  /// @throws Error when the robot, grid or options are invalid.
  StepModel(StepModelConfig config, ReferencePath path);

  /// Feet under the hips of a body at (x, y, yaw) on the ground, then the COM
  /// rule applied once (never the stance centre: the first triangle's
  /// diagonal passes through it). @throws Error if the robot cannot stand
  /// there: a foot off the map or on an invalid foothold, or out of reach.
  Transition start(const Eigen::Vector2d& p_W_xy, double yaw_rad) const;
  /// The start at the path's first point, facing along it.
  Transition start() const;

  /// Takes action `a` from `s` and writes the result into `out` (no
  /// allocation, except inside NLopt for a full `refine` step).
  StepOutcome step(const State& s, int a, Transition& out, StepPass pass = StepPass::kFull) const;

  /// True when `s`'s COM has come to the end of the path (see goal_tolerance_m).
  bool reached_goal(const State& s) const {
    return s.path.arclength_m >= path_.length_m() - config_.goal_tolerance_m;
  }

  /// The configuration the model was built with.
  const StepModelConfig& config() const { return config_; }
  /// The path the walk follows and the reward's progress is measured along.
  const ReferencePath& path() const { return path_; }
  /// The number of actions (the grid's targets); actions are 0 … count − 1.
  int action_count() const { return config_.grid.size(); }

 private:
  /// Looks up the ground under `foot` (its z is set from the map); false when
  /// the cell is off the map or invalid.
  bool ground_at(Eigen::Vector3d& foot, FootGround& ground) const;

  /// Moves the COM of `out.next` from `from_xy` toward the rule's target,
  /// falling back along the shift when the target is out of reach.
  bool shift_com(const std::array<Eigen::Vector3d, 4>& feet, Leg next_leg,
                 const Eigen::Vector2d& from_xy, Transition& out, StepPass pass) const;

  /// True when every leg of `stance` reaches its foot (no trig; no angles).
  bool legs_reach(const Stance& stance, const Eigen::Matrix3d& R_WB) const;

  /// True exactly when solve_legs would succeed; `longest2` as it gives it.
  bool legs_solvable(const Stance& stance, const Eigen::Matrix3d& R_WB, double& longest2) const;

  /// True when the swing leg reaches `target` once the body has crouched over
  /// the stance feet of `s` (by up to the feet's height spread, at most
  /// max_step_height_m), the stance legs still reaching their feet.
  bool swing_reaches_crouched(const State& s, Leg leg, const Eigen::Vector3d& target) const;

  StepModelConfig config_;
  ReferencePath path_;
  LegReach reach_;
};

}  // namespace footfall
