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

/// The names joined for messages and help texts: "a, b or c" (`last` before
/// the last one).
inline std::string join_names(std::span<const std::string_view> names,
                              std::string_view last = " or ") {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? last : std::string_view(", ");
    out += names[i];
  }
  return out;
}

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
    const std::string expected = join_names(names);
    throw Error("unknown " + std::string(what) + " '" + std::string(name) + "' (expected " +
                expected + ")");
  }

  constexpr std::span<const std::string_view> all() const { return names; }
};

}  // namespace footfall
