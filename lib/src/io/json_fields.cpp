#include "json_fields.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "footfall/error.hpp"

namespace footfall::io {

std::size_t key_distance(std::string_view a, std::string_view b) {
  const std::string_view shorter = a.size() < b.size() ? a : b;
  const std::string_view longer = a.size() < b.size() ? b : a;
  if (shorter.size() >= 3 && shorter.size() < longer.size() && longer.starts_with(shorter))
    return 1;
  // Optimal string alignment: Levenshtein plus swaps of neighbours ("lenght").
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::size_t> d((n + 1) * (m + 1));
  const auto at = [&](std::size_t i, std::size_t k) -> std::size_t& { return d[i * (m + 1) + k]; };
  for (std::size_t i = 0; i <= n; ++i) at(i, 0) = i;
  for (std::size_t k = 0; k <= m; ++k) at(0, k) = k;
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t k = 1; k <= m; ++k) {
      const std::size_t cost = a[i - 1] == b[k - 1] ? 0 : 1;
      at(i, k) = std::min({at(i - 1, k) + 1, at(i, k - 1) + 1, at(i - 1, k - 1) + cost});
      if (i > 1 && k > 1 && a[i - 1] == b[k - 2] && a[i - 2] == b[k - 1])
        at(i, k) = std::min(at(i, k), at(i - 2, k - 2) + 1);
    }
  return at(n, m);
}

std::string_view nearest_key(std::string_view key, KeyTable known) {
  std::string_view best;
  std::size_t best_d = 0;
  for (std::string_view k : known) {
    const std::size_t d = key_distance(key, k);
    if (best.empty() || d < best_d) {
      best = k;
      best_d = d;
    }
  }
  return best;
}

namespace {

/// Near enough to be a typo of it: a third of the key's letters, at least 2.
bool near(std::string_view key, std::string_view known) {
  return key_distance(key, known) <= std::max<std::size_t>(2, key.size() / 3);
}

std::string in_quotes(std::string_view key) { return std::string{"\""} + printable(key) + "\""; }

}  // namespace

void check_keys(const nlohmann::json& object, KeyTable known, const std::string& source,
                const std::string& where) {
  if (!object.is_object()) return;
  for (const auto& item : object.items()) {
    const std::string& key = item.key();
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    std::string message = source + ": unknown key " + in_quotes(key) + " " +
                          (where.empty() ? std::string{"at the top level"} : "in " + where);
    const std::string_view nearest = nearest_key(key, known);
    if (!nearest.empty() && near(key, nearest)) {
      message += " (did you mean " + in_quotes(nearest) + "?)";
    } else {
      message += " (known keys:";
      for (std::size_t i = 0; i < known.size(); ++i)
        message += std::string{i == 0 ? " " : ", "} + std::string(known[i]);
      message += ")";
    }
    throw Error(message);
  }
}

JsonFields::JsonFields(const nlohmann::json& j, std::string context)
    : j_(j), context_(std::move(context)) {
  if (!j_.is_object()) fail("expected a JSON object");
}

JsonFields::JsonFields(const nlohmann::json& j, std::string context, KeyTable known,
                       std::string source, std::string where)
    : j_(j),
      context_(std::move(context)),
      known_(known),
      checked_(true),
      source_(std::move(source)),
      where_(std::move(where)) {
  if (!j_.is_object()) fail("expected a JSON object");
  check_keys(j_, known_, source_, where_);
}

void JsonFields::check_table(const char* key) const {
  if (checked_ && std::find(known_.begin(), known_.end(), key) == known_.end())
    throw std::logic_error(std::string{"JSON parser reads '"} + key +
                           "', which is not in its key table");
}

bool JsonFields::has(const char* key) const {
  check_table(key);
  return j_.contains(key);
}

void JsonFields::fail(const std::string& what) const { throw Error(context_ + ": " + what); }

const nlohmann::json& JsonFields::at(const char* key) const {
  check_table(key);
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

JsonFields JsonFields::object(const char* key, KeyTable known) const {
  const auto& v = at(key);
  if (!v.is_object()) fail(std::string("'") + key + "' is not an object");
  return JsonFields(v, context_ + " (" + key + ")", known, source_.empty() ? context_ : source_,
                    where_.empty() ? std::string(key) : where_ + "." + key);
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
