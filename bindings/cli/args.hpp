#pragma once
// A command's options, parsed by CLI11: each is declared once with its value
// name, help, default and the values it takes (a range or a name table), and
// CLI11 checks them while parsing. Anything undeclared or malformed is a
// footfall::Error naming the option (main prints it and exits with status 2).

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace CLI {
class App;
}

namespace footfall::cli {

/// The values an option takes, checked while parsing.
struct Values {
  enum class Kind : std::uint8_t { kText, kWhole, kNumber, kSeed, kName };
  Kind kind{Kind::kText};
  double lo{0.0}, hi{0.0};  ///< kWhole, kNumber: the closed range
  /// kName: the library's parser of the name table (a `*_from_string`),
  /// whose Error is the message a bad name gets.
  std::function<void(const std::string&)> parse{};
};

/// A whole number in [lo, hi].
Values whole(long long lo, long long hi);
/// A finite number in [lo, hi].
Values number(double lo, double hi);
/// A non-negative 64-bit whole number (a random seed).
Values seed_values();
/// A name that `parse` (a `*_from_string` over a name table) accepts.
Values one_of(std::function<void(const std::string&)> parse);

struct OptionSpec {
  std::string name;        ///< without the leading "--"
  std::string value_name;  ///< empty for a flag
  std::string help;
  std::string default_value{};
  Values values{};
};

class Args {
 public:
  Args(std::string usage, std::string summary, std::vector<OptionSpec> specs);
  ~Args();
  Args(Args&&) noexcept;
  Args& operator=(Args&&) noexcept;

  /// Options that may not be given together with `owner`; giving one is the
  /// error "option '--X' <reason>" (e.g. "does not apply to --resume").
  void excludes(const std::string& owner, const std::vector<std::string>& others,
                std::string reason);

  /// Words without "--" that the command takes, named `name` in its usage line:
  /// one (a FILE) or, with `many`, any number.
  void positional(const std::string& name, bool many);
  /// The words given for a positional(), in order.
  [[nodiscard]] std::vector<std::string> words(const std::string& name) const;

  /// Parses `argv` (the words after the subcommand). @throws Error.
  void parse(std::span<char* const> argv);

  [[nodiscard]] bool help_requested() const { return help_; }
  [[nodiscard]] std::string help() const;

  [[nodiscard]] bool given(const std::string& name) const;
  [[nodiscard]] bool flag(const std::string& name) const { return given(name); }
  /// The value given, else the default.
  [[nodiscard]] std::string str(const std::string& name) const;
  /// A kWhole option's value. @throws Error naming the option for a default out of its range.
  [[nodiscard]] long long integer(const std::string& name) const;
  /// The same in a narrower range than the declared one (for one preset).
  [[nodiscard]] long long integer(const std::string& name, long long lo, long long hi) const;
  [[nodiscard]] std::uint64_t seed(const std::string& name) const;
  /// A kNumber option's value.
  [[nodiscard]] double number(const std::string& name) const;
  [[nodiscard]] double number(const std::string& name, double lo, double hi) const;

 private:
  const OptionSpec& spec(const std::string& name) const;
  void declare(const OptionSpec& spec);

  std::string usage_;
  std::string summary_;
  std::vector<OptionSpec> specs_;
  std::unique_ptr<CLI::App> app_;
  /// (owner, reason) of each excludes() list.
  std::vector<std::pair<std::string, std::string>> exclusions_;
  bool help_{false};
};

}  // namespace footfall::cli
