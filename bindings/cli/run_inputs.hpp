#pragma once
// The inputs a training checkpoint records besides the run's options (the
// terrain by content hash, its sampling, the path's ends), and the check that
// a resume gives the same ones.

#include <string>
#include <string_view>

#include "args.hpp"
#include "footfall/learning/step_model.hpp"
#include "footfall/learning/weights_io.hpp"

namespace footfall::cli {

/// "fnv1a64:<16 hex digits>" of `bytes`: tells a changed terrain file apart.
[[nodiscard]] std::string content_hash(std::string_view bytes);

/// The inputs of a `footfall train` run of `preset` on `model`, built from `args`
/// (--terrain, its sampling options, --start, --goal). Reads the terrain file
/// again for its hash.
[[nodiscard]] RunInputs run_inputs(const Args& args, const StepModel& model,
                                   const std::string& preset);

/// The command that resumes `checkpoint` with the inputs `run` recorded:
/// "footfall train --resume ck.json --terrain t.bt --start 0.4,0,0 --goal …".
[[nodiscard]] std::string resume_command(const std::string& checkpoint, const RunInputs& run);

/// @throws Error naming the checkpoint, the first input in which `now` differs
/// from `saved`, both values, and the command that resumes it.
void check_resume_inputs(const std::string& checkpoint, const RunInputs& saved,
                         const RunInputs& now);

}  // namespace footfall::cli
