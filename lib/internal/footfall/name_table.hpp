#pragma once
/// @file
/// Enum ↔ name tables for everything selected by name (COM rules, feature
/// sets, update rules, ...): one lookup, one error message format.

#include <array>
#include <span>
#include <string>
#include <string_view>

#include "footfall/error.hpp"

namespace footfall {

/// Names of the enumerators 0..N−1 of E, in order; `what` names the kind in errors.
template <typename E, std::size_t N>
struct NameTable {
  std::string_view what;
  std::array<std::string_view, N> names;

  constexpr std::string_view name(E e) const { return names[static_cast<std::size_t>(e)]; }

  /// @throws Error "unknown <what> '<name>' (expected a, b or c)".
  E parse(std::string_view name) const {
    for (std::size_t i = 0; i < N; ++i)
      if (names[i] == name) return static_cast<E>(i);
    std::string expected;
    for (std::size_t i = 0; i < N; ++i)
      expected += std::string(i == 0 ? "" : (i + 1 == N ? " or " : ", ")) + std::string(names[i]);
    throw Error("unknown " + std::string(what) + " '" + std::string(name) + "' (expected " +
                expected + ")");
  }

  constexpr std::span<const std::string_view> all() const { return names; }
};

}  // namespace footfall
