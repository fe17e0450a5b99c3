#pragma once
/// @file
/// The one exception type footfall throws for bad input, and the checking macro
/// that puts the offending values into its message.

#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace footfall {

/// `text` made safe to print: control bytes, escape codes and invalid UTF-8
/// become `\xNN` and text over `max_bytes` is cut with a note of its full
/// length. Escaping twice changes nothing more. A name or a piece of a file
/// echoed into a message goes through this (or quote_name()), so that one
/// long input is cut at 200 bytes and the rest of the message survives.
std::string printable(std::string_view text, std::size_t max_bytes = 200);

/// printable(text) in single quotes: `'name'`.
std::string quote_name(std::string_view text);

/// The longest message footfall prints; longer ones are cut (printable()).
inline constexpr std::size_t kMaxMessageBytes = 2000;

/// Bad input: a file, a config value or a request that footfall cannot use.
/// The message names the input and what is wrong with it. It is made safe to
/// print here, the one place every message passes: control bytes and escape
/// codes from a file or a name become `\xNN` and it is cut at
/// kMaxMessageBytes (printable()), for the CLI, Python and library callers
/// alike.
class Error : public std::runtime_error {
 public:
  /// `what` becomes the message, made printable and cut at kMaxMessageBytes.
  explicit Error(std::string_view what) : std::runtime_error(printable(what, kMaxMessageBytes)) {}
};

namespace detail {

/// Splits "a, b, c" (the stringised macro arguments) at top-level commas.
std::string_view next_name(std::string_view& names);

/// Throws the Error of a failed FOOTFALL_CHECK: the condition's text, then
/// each listed expression's text and value (17 significant digits).
template <typename... Values>
[[noreturn]] void check_failed(const char* condition, std::string_view names,
                               const Values&... values) {
  std::ostringstream out;
  out.precision(17);
  out << "check failed: " << condition << " (";
  bool first = true;
  ((out << (first ? "" : ", ") << next_name(names) << " = " << values, first = false), ...);
  out << ")";
  throw Error(out.str());
}

}  // namespace detail
}  // namespace footfall

/// Throws footfall::Error when `cond` is false, naming the condition and the
/// values of the listed expressions: FOOTFALL_CHECK(cell_m > 0, cell_m).
#define FOOTFALL_CHECK(cond, ...)                                         \
  do {                                                                    \
    if (!(cond)) [[unlikely]]                                             \
      ::footfall::detail::check_failed(#cond, #__VA_ARGS__, __VA_ARGS__); \
  } while (false)
