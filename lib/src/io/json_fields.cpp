#include "json_fields.hpp"

#include <cmath>

#include "footfall/error.hpp"

namespace footfall::io {

JsonFields::JsonFields(const nlohmann::json& j, std::string context)
    : j_(j), context_(std::move(context)) {
  if (!j_.is_object()) fail("expected a JSON object");
}

void JsonFields::fail(const std::string& what) const { throw Error(context_ + ": " + what); }

const nlohmann::json& JsonFields::at(const char* key) const {
  const auto it = j_.find(key);
  if (it == j_.end()) fail(std::string("key '") + key + "' is missing");
  return *it;
}

double JsonFields::number(const char* key) const {
  const auto& v = at(key);
  if (!v.is_number()) fail(std::string("'") + key + "' is not a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) fail(std::string("'") + key + "' is not finite");
  return d;
}

long long JsonFields::integer(const char* key) const {
  const auto& v = at(key);
  if (!v.is_number_integer()) fail(std::string("'") + key + "' is not a whole number");
  return v.get<long long>();
}

int JsonFields::int_in(const char* key, int lo, int hi) const {
  const auto& v = at(key);
  if (v.is_number_unsigned() && v.get<unsigned long long>() > static_cast<unsigned long long>(hi))
    fail(std::string("'") + key + "' " + v.dump() + " is outside " + std::to_string(lo) + ".." +
         std::to_string(hi));
  const long long x = integer(key);
  if (x < lo || x > hi)
    fail(std::string("'") + key + "' " + std::to_string(x) + " is outside " + std::to_string(lo) +
         ".." + std::to_string(hi));
  return static_cast<int>(x);
}

bool JsonFields::boolean(const char* key) const {
  const auto& v = at(key);
  if (!v.is_boolean()) fail(std::string("'") + key + "' is not true or false");
  return v.get<bool>();
}

std::string JsonFields::string(const char* key) const {
  const auto& v = at(key);
  if (!v.is_string()) fail(std::string("'") + key + "' is not a string");
  return v.get<std::string>();
}

JsonFields JsonFields::object(const char* key) const {
  const auto& v = at(key);
  if (!v.is_object()) fail(std::string("'") + key + "' is not an object");
  return JsonFields(v, context_ + " (" + key + ")");
}

Eigen::VectorXd JsonFields::vector(const char* key, Eigen::Index size) const {
  const auto& v = at(key);
  if (!v.is_array()) fail(std::string("'") + key + "' is not an array");
  if (size >= 0 && static_cast<Eigen::Index>(v.size()) != size)
    fail(std::string("'") + key + "' has " + std::to_string(v.size()) + " values, expected " +
         std::to_string(size));
  Eigen::VectorXd out(static_cast<Eigen::Index>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!v[i].is_number() || !std::isfinite(v[i].get<double>()))
      fail(std::string("'") + key + "'[" + std::to_string(i) + "] is not a finite number");
    out[static_cast<Eigen::Index>(i)] = v[i].get<double>();
  }
  return out;
}

nlohmann::json parse_json(const std::string& text, const std::string& source) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    // parse_error, and out_of_range for a number too large for a double
    // (found by fuzz_weights: 3.8e85638555701).
    throw Error(source + ": not valid JSON (" + e.what() + ")");
  }
}

nlohmann::json to_json_array(const Eigen::VectorXd& v) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

}  // namespace footfall::io
