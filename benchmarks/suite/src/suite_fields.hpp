#pragma once
// Reading a suite manifest's fields: typed values with errors that name the
// file and the field (private to the suite parser: suite_manifest.cpp,
// suite_pairs.cpp, suite_terrains.cpp).

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "footfall/bench/suite.hpp"
#include "io/json_fields.hpp"

namespace footfall::bench::manifest {

using nlohmann::json;

/// Errors say which file and which field.
struct Where {
  std::string what;
  [[noreturn]] void fail(const std::string& field, const std::string& message) const;
};

/// Refuses a key of the object `j` at `field` ("" for the top level) that
/// `keys` does not hold.
void known_keys(const Where& where, const json& j, io::KeyTable keys, const std::string& field);

/// Names become CSV fields and OMPL log values: keep them plain.
void check_name(const Where& where, const std::string& field, const std::string& name);

/// `j[key]`, which must be there.
[[nodiscard]] const json& member(const Where& where, const json& j, const std::string& field,
                                 const char* key);
/// A finite number in [lo, hi].
[[nodiscard]] double number(const Where& where, const json& j, const std::string& field, double lo,
                            double hi);
/// An integer in [lo, hi].
[[nodiscard]] long long integer(const Where& where, const json& j, const std::string& field,
                                long long lo, long long hi);
[[nodiscard]] std::string string(const Where& where, const json& j, const std::string& field);
/// An array of `count` numbers, each in [lo, hi].
[[nodiscard]] std::vector<double> numbers(const Where& where, const json& j,
                                          const std::string& field, std::size_t count,
                                          double lo = -1e6, double hi = 1e6);
/// A seed: an integer in [0, 2^62].
[[nodiscard]] std::uint64_t seed(const Where& where, const json& j, const std::string& field);

/// `path` taken from `base_dir` when it is relative.
[[nodiscard]] std::string resolve(const std::string& base_dir, const std::string& path);
/// @throws Error naming `what` for text that is not JSON.
[[nodiscard]] json parse_json(const std::string& text, const std::string& what);

/// An object's "start" [x, y, yaw] and "goal" [x, y].
[[nodiscard]] StartGoal start_goal(const Where& where, const json& j, const std::string& field);
/// A "sample" object; the defaults for null.
[[nodiscard]] terrain::SampleOptions sample_options(const Where& where, const json& j,
                                                    const std::string& field);
/// A footstep search by name.
[[nodiscard]] planners::FootstepSearchKind search_kind(const Where& where, const json& j,
                                                       const std::string& field);

}  // namespace footfall::bench::manifest
