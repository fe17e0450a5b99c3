#pragma once
// A small, strict command-line parser: every option is declared with its help
// text; anything undeclared or malformed is a footfall::Error naming it.

#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

namespace footfall::cli {

struct OptionSpec {
  std::string name;        ///< without the leading "--"
  std::string value_name;  ///< empty for a flag
  std::string help;
  std::string default_value{};
};

class Args {
 public:
  Args(std::string usage, std::string summary, std::vector<OptionSpec> specs);

  /// Parses `argv` (the words after the subcommand). @throws Error.
  void parse(std::span<char* const> argv);

  bool help_requested() const { return help_; }
  std::string help() const;

  bool given(const std::string& name) const { return values_.count(name) != 0; }
  bool flag(const std::string& name) const { return given(name); }
  std::string str(const std::string& name) const;
  /// @throws Error naming the option when the value is not an integer in [lo, hi].
  long long integer(const std::string& name, long long lo, long long hi) const;
  std::uint64_t seed(const std::string& name) const;
  /// @throws Error naming the option when the value is not a number in [lo, hi].
  double number(const std::string& name, double lo, double hi) const;

 private:
  const OptionSpec& spec(const std::string& name) const;

  std::string usage_;
  std::string summary_;
  std::vector<OptionSpec> specs_;
  std::map<std::string, std::string> values_;
  bool help_{false};
};

}  // namespace footfall::cli
