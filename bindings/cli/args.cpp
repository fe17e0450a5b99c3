#include "args.hpp"

#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <sstream>

#include "footfall/error.hpp"
#include "footfall/name_table.hpp"

namespace footfall::cli {

namespace {

/// Why `text` is not a whole number in [lo, hi], or "" when it is one.
std::string whole_error(const std::string& text, double lo, double hi, long long* out = nullptr) {
  long long v = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc{} || ptr != text.data() + text.size() || v < lo || v > hi)
    return "'" + text + "' is not a whole number in [" +
           std::to_string(static_cast<long long>(lo)) + ", " +
           std::to_string(static_cast<long long>(hi)) + "]";
  if (out) *out = v;
  return {};
}

std::string seed_error(const std::string& text, std::uint64_t* out = nullptr) {
  std::uint64_t v = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc{} || ptr != text.data() + text.size())
    return "'" + text + "' is not a non-negative whole number";
  if (out) *out = v;
  return {};
}

std::string number_error(const std::string& text, double lo, double hi, double* out = nullptr) {
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc{} || ptr != text.data() + text.size() || !std::isfinite(v) || v < lo ||
      v > hi) {
    std::ostringstream msg;
    msg << "'" << text << "' is not a number in [" << lo << ", " << hi << "]";
    return msg.str();
  }
  if (out) *out = v;
  return {};
}

std::string values_error(const Values& values, const std::string& text) {
  switch (values.kind) {
    case Values::Kind::kText:
      return {};
    case Values::Kind::kWhole:
      return whole_error(text, values.lo, values.hi);
    case Values::Kind::kNumber:
      return number_error(text, values.lo, values.hi);
    case Values::Kind::kSeed:
      return seed_error(text);
    case Values::Kind::kName:
      try {
        values.parse(text);
        return {};
      } catch (const Error& e) {
        return e.what();
      }
  }
  return {};
}

/// "--name: text" (CLI11's form of an option's error) as "option '--name': text".
std::string option_message(const std::string& what) {
  const auto colon = what.find(": ");
  if (what.rfind("--", 0) != 0 || colon == std::string::npos) return what;
  return "option '" + what.substr(0, colon) + "': " + what.substr(colon + 2);
}

}  // namespace

Values whole(long long lo, long long hi) {
  return {Values::Kind::kWhole, static_cast<double>(lo), static_cast<double>(hi), {}};
}
Values number(double lo, double hi) { return {Values::Kind::kNumber, lo, hi, {}}; }
Values seed_values() { return {Values::Kind::kSeed, 0.0, 0.0, {}}; }
Values one_of(std::function<void(const std::string&)> parse) {
  return {Values::Kind::kName, 0.0, 0.0, std::move(parse)};
}

Args::Args(std::string usage, std::string summary, std::vector<OptionSpec> specs)
    : usage_(std::move(usage)),
      summary_(std::move(summary)),
      specs_(std::move(specs)),
      app_(std::make_unique<CLI::App>(summary_)) {
  app_->set_help_flag("--help,-h", "show this help and exit");
  app_->allow_extras();  // reported below in footfall's words
  for (const OptionSpec& s : specs_) declare(s);
}

Args::~Args() = default;
Args::Args(Args&&) noexcept = default;
Args& Args::operator=(Args&&) noexcept = default;

void Args::declare(const OptionSpec& s) {
  CLI::Option* option = nullptr;
  if (s.value_name.empty()) {
    option = app_->add_flag("--" + s.name, s.help);
    option->disable_flag_override();
  } else {
    option = app_->add_option("--" + s.name, CLI::callback_t{}, s.help, false);
    option->type_name(s.value_name)->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
    if (s.values.kind != Values::Kind::kText) {
      const Values values = s.values;
      option->check(CLI::Validator(
          [values](std::string& text) { return values_error(values, text); }, s.value_name));
    }
  }
}

void Args::excludes(const std::string& owner, const std::vector<std::string>& others,
                    std::string reason) {
  CLI::Option* own = app_->get_option("--" + owner);
  for (const std::string& o : others) own->excludes(app_->get_option("--" + o));
  exclusions_.emplace_back("--" + owner, std::move(reason));
}

void Args::positional(const std::string& name, bool many) {
  app_->add_option(name, CLI::callback_t{}, "", false)
      ->expected(many ? CLI::detail::expected_max_vector_size : 1);
}

std::vector<std::string> Args::words(const std::string& name) const {
  return app_->get_option(name)->results();
}

const OptionSpec& Args::spec(const std::string& name) const {
  for (const auto& s : specs_)
    if (s.name == name) return s;
  throw Error("unknown option '--" + name + "' (see --help)");
}

void Args::parse(std::span<char* const> argv) {
  std::vector<std::string> words(argv.rbegin(), argv.rend());  // CLI11 takes them reversed
  try {
    app_->parse(words);
  } catch (const CLI::CallForHelp&) {
    help_ = true;
    return;
  } catch (const CLI::ArgumentMismatch& e) {
    // "--name: 1 required S missing" or "--name was given a disallowed flag override".
    const std::string what = e.what();
    std::string name = what.substr(0, what.find_first_of(": "));
    name.erase(0, name.find_first_not_of('-'));  // the override message names it bare
    const OptionSpec& s = spec(name);
    if (s.value_name.empty()) throw Error("option '--" + name + "' takes no value");
    throw Error("option '--" + name + "' needs a value <" + s.value_name + ">");
  } catch (const CLI::ExcludesError& e) {
    // "--a excludes --b": one of them owns an excludes() list.
    const std::string what = e.what();
    const std::string a = what.substr(0, what.find(' ')), b = what.substr(what.rfind(' ') + 1);
    for (const auto& [owner, reason] : exclusions_) {
      if (owner == a) throw Error("option '" + b + "' " + reason);
      if (owner == b) throw Error("option '" + a + "' " + reason);
    }
    throw Error(what);
  } catch (const CLI::ParseError& e) {
    throw Error(option_message(e.what()));
  }
  const std::vector<std::string> extra = app_->remaining();
  if (!extra.empty()) {
    const std::string& word = extra.front();
    if (word.rfind("-", 0) == 0)
      throw Error("unknown option '" + word.substr(0, word.find('=')) + "' (see --help)");
    throw Error("unexpected argument '" + word + "' (see --help)");
  }
}

bool Args::given(const std::string& name) const {
  (void)spec(name);
  return app_->get_option("--" + name)->count() > 0;
}

std::string Args::str(const std::string& name) const {
  const OptionSpec& s = spec(name);
  const CLI::Option* option = app_->get_option("--" + name);
  return option->count() > 0 ? option->as<std::string>() : s.default_value;
}

long long Args::integer(const std::string& name) const {
  const Values& v = spec(name).values;
  FOOTFALL_CHECK(v.kind == Values::Kind::kWhole, name);
  return integer(name, static_cast<long long>(v.lo), static_cast<long long>(v.hi));
}

long long Args::integer(const std::string& name, long long lo, long long hi) const {
  long long out = 0;
  const std::string error =
      whole_error(str(name), static_cast<double>(lo), static_cast<double>(hi), &out);
  if (!error.empty()) throw Error("option '--" + name + "': " + error);
  return out;
}

std::uint64_t Args::seed(const std::string& name) const {
  std::uint64_t out = 0;
  const std::string error = seed_error(str(name), &out);
  if (!error.empty()) throw Error("option '--" + name + "': " + error);
  return out;
}

double Args::number(const std::string& name) const {
  const Values& v = spec(name).values;
  FOOTFALL_CHECK(v.kind == Values::Kind::kNumber, name);
  return number(name, v.lo, v.hi);
}

double Args::number(const std::string& name, double lo, double hi) const {
  double out = 0.0;
  const std::string error = number_error(str(name), lo, hi, &out);
  if (!error.empty()) throw Error("option '--" + name + "': " + error);
  return out;
}

std::string Args::help() const {
  std::ostringstream out;
  out << "usage: " << usage_ << "\n\n" << summary_ << "\n\noptions:\n";
  std::vector<OptionSpec> all = specs_;
  all.push_back({"help", "", "show this help and exit"});
  for (const auto& s : all) {
    std::string left = "  --" + s.name + (s.value_name.empty() ? "" : " <" + s.value_name + ">");
    if (left.size() < 30) left.resize(30, ' ');
    out << left << " " << s.help;
    if (!s.default_value.empty()) out << " [default: " << s.default_value << "]";
    out << "\n";
  }
  return out.str();
}

}  // namespace footfall::cli
