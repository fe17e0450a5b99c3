#pragma once
/// @file
/// Evaluates a scorer greedily: walk until a fall, Stuck, the goal or the step cap.

#include <cstdint>
#include <string_view>
#include <vector>

#include "footfall/learning/scorer.hpp"
#include "footfall/learning/step_model.hpp"

namespace footfall {

/// Why a walk stopped.
enum class WalkEnd : std::uint8_t {
  kStepCap,  ///< "cap": walked the whole budget
  kFall,     ///< "fall": the next state's margin went below −ε
  kStuck,    ///< "stuck": no feasible action
  kGoal,     ///< "goal": the COM came to the end of the path
};
/// The end's name ("cap").
std::string_view to_string(WalkEnd end);

/// The budget and seed of one walk.
struct WalkOptions {
  int max_steps{1000};    ///< the step cap: after this many steps the walk ends (kStepCap)
  std::uint64_t seed{1};  ///< tie-breaks
  bool record{false};     ///< keep every state in `track`
};

/// How one walk went.
struct WalkResult {
  int steps{0};                    ///< stable steps taken (a step that falls does not count)
  WalkEnd end{WalkEnd::kStepCap};  ///< why the walk stopped
  double min_margin_m{0.0};        ///< over the stable states, the start included
  double mean_margin_m{0.0};       ///< mean stability margin over the same states
  double progress_m{0.0};          ///< arclength gained along the path, start to last stable state
  int com_fallbacks{0};            ///< steps where the COM rule's target was out of reach
  std::vector<State> track;        ///< with `record`: the start and every stable state
};

/// Greedy walk from the model's start. @throws Error for max_steps < 0.
WalkResult walk(const StepModel& model, const Scorer& scorer, const WalkOptions& options);

}  // namespace footfall
