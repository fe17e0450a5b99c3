#pragma once
// Private helper: typed access to JSON fields with errors that name the
// source and the key. nlohmann/json stays out of footfall's public headers.

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <string_view>

namespace footfall::io {

/// The keys one kind of JSON object may hold. Each format writes its table
/// once, beside its parser, and the parser reads only keys of the table.
using KeyTable = std::span<const std::string_view>;

/// Edit distance between two keys (insertions, deletions, substitutions and
/// swaps of neighbours each count 1; a key that is a prefix of the other, 3
/// characters or more, counts 1).
std::size_t key_distance(std::string_view a, std::string_view b);

/// The key of `known` nearest to `key` (the first of equals); "" when `known` is empty.
std::string_view nearest_key(std::string_view key, KeyTable known);

/// @throws Error for the first key of `object` that `known` does not hold:
/// `<source>: unknown key "seed" in <where> (did you mean "seeds"?)`, or with
/// the known keys listed when none is near. `where` names the object
/// ("scorers[0]"); "" is the top level. A non-object is left to the parser.
void check_keys(const nlohmann::json& object, KeyTable known, const std::string& source,
                const std::string& where);

class JsonFields {
 public:
  JsonFields(const nlohmann::json& j, std::string context);
  /// Also refuses keys not in `known` (check_keys); then reading a key that
  /// is not in `known` is a bug in the parser (std::logic_error).
  /// @param source names the file in the unknown-key message, `where` the object.
  JsonFields(const nlohmann::json& j, std::string context, KeyTable known, std::string source,
             std::string where = "");

  const nlohmann::json& at(const char* key) const;
  bool has(const char* key) const;
  double number(const char* key) const;      ///< finite number
  long long integer(const char* key) const;  ///< whole number
  /// A whole number in [lo, hi], for an int field: never truncated.
  int int_in(const char* key, int lo, int hi) const;
  bool boolean(const char* key) const;
  std::string string(const char* key) const;
  JsonFields object(const char* key) const;
  /// The object at `key`, its keys checked against `known`.
  JsonFields object(const char* key, KeyTable known) const;
  /// An array of finite numbers of length `size` (−1: any length).
  Eigen::VectorXd vector(const char* key, Eigen::Index size) const;

  [[noreturn]] void fail(const std::string& what) const;
  const std::string& context() const { return context_; }

 private:
  void check_table(const char* key) const;

  const nlohmann::json& j_;
  std::string context_;
  KeyTable known_{};
  bool checked_{false};
  std::string source_;
  std::string where_;
};

/// Parses `text`; @throws Error "<source>: not valid JSON (...)".
nlohmann::json parse_json(const std::string& text, const std::string& source);

/// An Eigen vector as a JSON array.
nlohmann::json to_json_array(const Eigen::VectorXd& v);

}  // namespace footfall::io
