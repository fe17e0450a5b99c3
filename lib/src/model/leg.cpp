#include "footfall/model/leg.hpp"

#include <string>

#include "footfall/error.hpp"

namespace footfall {

std::string_view to_string(Leg leg) {
  switch (leg) {
    case Leg::kLF:
      return "LF";
    case Leg::kRF:
      return "RF";
    case Leg::kLH:
      return "LH";
    case Leg::kRH:
      return "RH";
  }
  return "?";
}

Leg leg_from_string(std::string_view name) {
  for (Leg leg : kLegs) {
    if (name == to_string(leg) || name == std::to_string(report_number(leg))) return leg;
  }
  throw Error("unknown leg '" + std::string(name) + "' (expected LF, RF, LH, RH or 1..4)");
}

}  // namespace footfall
