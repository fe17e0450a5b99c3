#pragma once
// Shared between the learning and planning bindings.
#include <memory>
#include <string>

#include "footfall/learning/scorer.hpp"
#include "footfall/learning/weights_io.hpp"

namespace footfall::python {

/// 'learned' (owning `weights`), 'hand', 'zero' or 'random'. @throws Error.
std::shared_ptr<const Scorer> scorer_by_name(const std::string& name,
                                             std::shared_ptr<const WeightsFile> weights,
                                             const RobotModel& robot);

}  // namespace footfall::python
