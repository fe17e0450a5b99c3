#pragma once
/// @file
/// Leg identifiers, their names in the field's conventions, and the gait sequence.

#include <array>
#include <cstdint>
#include <string_view>

namespace footfall {

/// The four legs, numbered as in the report: 1 = LF, 2 = RF, 3 = LH, 4 = RH.
/// The enumerator's value is the report's number minus one.
enum class Leg : std::uint8_t { kLF = 0, kRF = 1, kLH = 2, kRH = 3 };

/// All four legs in enumerator order, to loop over.
inline constexpr std::array<Leg, 4> kLegs{Leg::kLF, Leg::kRF, Leg::kLH, Leg::kRH};

/// True for the left legs (LF, LH).
constexpr bool is_left(Leg leg) { return leg == Leg::kLF || leg == Leg::kLH; }

/// Index 0..3 for arrays of per-leg values.
constexpr int index(Leg leg) { return static_cast<int>(leg); }

/// ANYmal-style name: "LF", "RF", "LH", "RH".
std::string_view to_string(Leg leg);
/// The report's leg number, 1..4.
constexpr int report_number(Leg leg) { return index(leg) + 1; }
/// Parses "LF"/"RF"/"LH"/"RH" or "1".."4". @throws Error for anything else.
Leg leg_from_string(std::string_view name);

/// The lift sequence 1-4-2-3 (LF, RH, RF, LH), cyclic: the leg that lifts after `leg`.
constexpr Leg next_in_sequence(Leg leg) {
  switch (leg) {
    case Leg::kLF:
      return Leg::kRH;
    case Leg::kRH:
      return Leg::kRF;
    case Leg::kRF:
      return Leg::kLH;
    case Leg::kLH:
      return Leg::kLF;
  }
  return Leg::kLF;
}

}  // namespace footfall
