#pragma once
// Private helper: typed access to JSON fields with errors that name the
// source and the key. nlohmann/json stays out of footfall's public headers.

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>

namespace footfall::io {

class JsonFields {
 public:
  JsonFields(const nlohmann::json& j, std::string context);

  const nlohmann::json& at(const char* key) const;
  double number(const char* key) const;      ///< finite number
  long long integer(const char* key) const;  ///< whole number
  /// A whole number in [lo, hi], for an int field: never truncated.
  int int_in(const char* key, int lo, int hi) const;
  bool boolean(const char* key) const;
  std::string string(const char* key) const;
  JsonFields object(const char* key) const;
  /// An array of finite numbers of length `size` (−1: any length).
  Eigen::VectorXd vector(const char* key, Eigen::Index size) const;

  [[noreturn]] void fail(const std::string& what) const;
  const std::string& context() const { return context_; }

 private:
  const nlohmann::json& j_;
  std::string context_;
};

/// Parses `text`; @throws Error "<source>: not valid JSON (...)".
nlohmann::json parse_json(const std::string& text, const std::string& source);

/// An Eigen vector as a JSON array.
nlohmann::json to_json_array(const Eigen::VectorXd& v);

}  // namespace footfall::io
