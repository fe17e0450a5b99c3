// Typed fields of a suite manifest.

#include "suite_fields.hpp"

#include <array>
#include <cmath>
#include <filesystem>
#include <string_view>

#include "footfall/error.hpp"

namespace footfall::bench::manifest {

namespace {

using std::string_view_literals::operator""sv;

constexpr std::array kSampleKeys{"cell"sv, "clearance"sv, "max_surface_z"sv};

}  // namespace

void Where::fail(const std::string& field, const std::string& message) const {
  throw Error(what + ": " + field + ": " + message);
}

void known_keys(const Where& where, const json& j, io::KeyTable keys, const std::string& field) {
  io::check_keys(j, keys, where.what, field);
}

void check_name(const Where& where, const std::string& field, const std::string& name) {
  if (name.empty() || name.size() > 128) where.fail(field, "must be 1 to 128 characters");
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
      where.fail(field, "'" + name + "' may hold only letters, digits, '_', '-' and '.'");
}

const json& member(const Where& where, const json& j, const std::string& field, const char* key) {
  if (!j.is_object() || !j.contains(key)) where.fail(field, std::string("needs '") + key + "'");
  return j.at(key);
}

double number(const Where& where, const json& j, const std::string& field, double lo, double hi) {
  if (!j.is_number()) where.fail(field, "must be a number");
  const double value = j.get<double>();
  if (!std::isfinite(value) || value < lo || value > hi)
    where.fail(field, "must be a finite number in [" + std::to_string(lo) + ", " +
                          std::to_string(hi) + "]");
  return value;
}

long long integer(const Where& where, const json& j, const std::string& field, long long lo,
                  long long hi) {
  if (!j.is_number_integer() && !j.is_number_unsigned()) where.fail(field, "must be an integer");
  const long long value = j.is_number_unsigned()
                              ? static_cast<long long>(std::min<std::uint64_t>(
                                    j.get<std::uint64_t>(), static_cast<std::uint64_t>(hi) + 1))
                              : j.get<long long>();
  if (value < lo || value > hi)
    where.fail(field,
               "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return value;
}

std::string string(const Where& where, const json& j, const std::string& field) {
  if (!j.is_string()) where.fail(field, "must be a string");
  return j.get<std::string>();
}

std::vector<double> numbers(const Where& where, const json& j, const std::string& field,
                            std::size_t count, double lo, double hi) {
  if (!j.is_array() || j.size() != count)
    where.fail(field, "must be an array of " + std::to_string(count) + " numbers");
  std::vector<double> values;
  for (std::size_t i = 0; i < count; ++i)
    values.push_back(number(where, j[i], field + "[" + std::to_string(i) + "]", lo, hi));
  return values;
}

std::uint64_t seed(const Where& where, const json& j, const std::string& field) {
  return static_cast<std::uint64_t>(integer(where, j, field, 0, (1LL << 62)));
}

std::string resolve(const std::string& base_dir, const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty() || fs::path(path).is_absolute() || base_dir.empty()) return path;
  return (fs::path(base_dir) / path).lexically_normal().string();
}

json parse_json(const std::string& text, const std::string& what) {
  try {
    return json::parse(text);
  } catch (const json::exception& e) {
    throw Error(what + ": not valid JSON (" + e.what() + ")");
  }
}

StartGoal start_goal(const Where& where, const json& j, const std::string& field) {
  const auto start = numbers(where, member(where, j, field, "start"), field + ".start", 3);
  const auto goal = numbers(where, member(where, j, field, "goal"), field + ".goal", 2);
  return {{start[0], start[1], start[2]}, {goal[0], goal[1]}};
}

terrain::SampleOptions sample_options(const Where& where, const json& j, const std::string& field) {
  terrain::SampleOptions options;
  if (j.is_null()) return options;
  if (!j.is_object()) where.fail(field, "must be an object");
  known_keys(where, j, kSampleKeys, field);
  for (const auto& [key, value] : j.items()) {
    if (key == "cell")
      options.cell_m = number(where, value, field + ".cell", 1e-4, 10.0);
    else if (key == "clearance")
      options.ceiling_clearance_m = number(where, value, field + ".clearance", 1e-3, 100.0);
    else if (key == "max_surface_z")
      options.max_surface_z_m = number(where, value, field + ".max_surface_z", -1e4, 1e4);
  }
  return options;
}

planners::FootstepSearchKind search_kind(const Where& where, const json& j,
                                         const std::string& field) {
  try {
    return planners::footstep_search_from_string(string(where, j, field));
  } catch (const Error& e) {
    where.fail(field, e.what());
  }
}

}  // namespace footfall::bench::manifest
