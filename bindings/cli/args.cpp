#include "args.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

#include "footfall/error.hpp"

namespace footfall::cli {

Args::Args(std::string usage, std::string summary, std::vector<OptionSpec> specs)
    : usage_(std::move(usage)), summary_(std::move(summary)), specs_(std::move(specs)) {}

const OptionSpec& Args::spec(const std::string& name) const {
  for (const auto& s : specs_)
    if (s.name == name) return s;
  throw Error("unknown option '--" + name + "' (see --help)");
}

void Args::parse(std::span<char* const> argv) {
  for (std::size_t i = 0; i < argv.size(); ++i) {
    std::string word = argv[i];
    if (word == "--help" || word == "-h") {
      help_ = true;
      continue;
    }
    if (word.rfind("--", 0) != 0) throw Error("unexpected argument '" + word + "' (see --help)");
    word = word.substr(2);
    std::string value;
    const auto eq = word.find('=');
    const bool inline_value = eq != std::string::npos;
    if (inline_value) {
      value = word.substr(eq + 1);
      word = word.substr(0, eq);
    }
    const OptionSpec& s = spec(word);
    if (s.value_name.empty()) {
      if (inline_value) throw Error("option '--" + word + "' takes no value");
      values_.insert_or_assign(word, std::string(1, '1'));
      continue;
    }
    if (!inline_value) {
      if (i + 1 >= argv.size())
        throw Error("option '--" + word + "' needs a value <" + s.value_name + ">");
      value = argv[++i];
    }
    values_[word] = value;
  }
}

std::string Args::str(const std::string& name) const {
  const OptionSpec& s = spec(name);
  const auto it = values_.find(name);
  return it == values_.end() ? s.default_value : it->second;
}

long long Args::integer(const std::string& name, long long lo, long long hi) const {
  const std::string v = str(name);
  long long out = 0;
  const auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
  if (ec != std::errc{} || ptr != v.data() + v.size() || out < lo || out > hi)
    throw Error("option '--" + name + "': '" + v + "' is not a whole number in [" +
                std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return out;
}

std::uint64_t Args::seed(const std::string& name) const {
  const std::string v = str(name);
  std::uint64_t out = 0;
  const auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
  if (ec != std::errc{} || ptr != v.data() + v.size())
    throw Error("option '--" + name + "': '" + v + "' is not a non-negative whole number");
  return out;
}

double Args::number(const std::string& name, double lo, double hi) const {
  const std::string v = str(name);
  double out = 0.0;
  const auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
  if (ec != std::errc{} || ptr != v.data() + v.size() || !std::isfinite(out) || out < lo ||
      out > hi) {
    std::ostringstream msg;
    msg << "option '--" << name << "': '" << v << "' is not a number in [" << lo << ", " << hi
        << "]";
    throw Error(msg.str());
  }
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
