// ompl.log: the runs in OMPL's benchmark log format, one "planner" per scorer
// (and COM rule, when the suite has several), readable by
// ompl_benchmark_statistics.

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <variant>

#include "footfall/bench/run_columns.hpp"
#include "footfall/versions.hpp"
#include "output_files.hpp"
#include "summary_cells.hpp"

namespace footfall::bench {

namespace {

/// An ENUM column's values: its names, else the rows' values in order of first appearance.
std::vector<std::string> enum_values(const Column& column, const std::vector<RunRow>& rows) {
  std::vector<std::string> values;
  if (column.names) {
    for (std::string_view name : column.names()) values.emplace_back(name);
    return values;
  }
  for (const RunRow& row : rows) {
    const std::string value = std::get<std::string>(column.get(row));
    if (std::find(values.begin(), values.end(), value) == values.end()) values.push_back(value);
  }
  return values;
}

/// A column's value as the OMPL log writes it: an ENUM's index, a real with
/// 9 digits (nan for none), a count, a flag as 0 or 1, or the text.
std::string ompl_value(const ColumnValue& value, bool is_enum,
                       const std::vector<std::string>& values) {
  if (is_enum) {
    const auto& text = std::get<std::string>(value);
    return std::to_string(std::find(values.begin(), values.end(), text) - values.begin());
  }
  if (const auto* real = std::get_if<double>(&value))
    return std::isfinite(*real) ? fmt(*real, "%.9g") : std::string("nan");
  if (const auto* count = std::get_if<std::uint64_t>(&value)) return std::to_string(*count);
  if (const auto* flag = std::get_if<bool>(&value)) return *flag ? "1" : "0";
  return std::get<std::string>(value);
}

std::string host_name() {
  char host[256] = "unknown";
  if (::gethostname(host, sizeof host - 1) != 0) std::snprintf(host, sizeof host, "unknown");
  host[sizeof host - 1] = '\0';
  return host;
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M:%S", std::gmtime(&now));
  return date;
}

/// The CPU's "model name" line of /proc/cpuinfo, with its newline; "" when there is none.
std::string cpu_model_line() {
  std::ifstream cpu("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpu, line))
    if (line.rfind("model name", 0) == 0) return line + "\n";
  return "";
}

std::size_t terrain_count(const std::vector<RunRow>& rows) {
  std::vector<std::string> terrains;
  for (const RunRow& row : rows)
    if (std::find(terrains.begin(), terrains.end(), row.terrain) == terrains.end())
      terrains.push_back(row.terrain);
  return terrains.size();
}

/// The OMPL "planner" of a run: its scorer, and its COM rule when the suite has several.
std::string planner_name(const SuiteInfo& suite, const std::string& scorer, ComRule rule) {
  return suite.com_rules.size() > 1 ? scorer + "_" + std::string(to_string(rule)) : scorer;
}

void write_experiment(std::ostringstream& o, const SuiteInfo& suite,
                      const std::vector<RunRow>& rows, double seconds) {
  o << "footfall version " << footfall::version() << "\n";
  o << "Experiment " << suite.name << "\n";
  o << "3 experiment properties\n";
  o << "suite_runs INTEGER = " << suite.total_runs << "\n";
  o << "terrains INTEGER = " << terrain_count(rows) << "\n";
  o << "max_steps INTEGER = " << suite.max_steps << "\n";
  o << "Running on " << host_name() << "\n";
  o << "Starting at " << utc_now() << "\n";
  o << "<<<|\n"
    << suite.text << (suite.text.empty() || suite.text.back() != '\n' ? "\n" : "") << "|>>>\n";
  o << "<<<|\n" << cpu_model_line() << "|>>>\n";
  o << (suite.seeds.empty() ? 0 : suite.seeds.front()) << " is the random seed\n";
  o << suite.max_time_s << " seconds per run\n";
  o << "0 MB per run\n";
  // Runs per planner: the same for every planner in a complete suite.
  std::map<std::string, int> per_planner;
  for (const RunRow& row : rows) ++per_planner[planner_name(suite, row.scorer, row.com_rule)];
  o << (per_planner.empty() ? 0 : per_planner.begin()->second) << " runs per planner\n";
  o << seconds << " seconds spent to collect the data\n";
}

void write_enum_types(std::ostringstream& o, const std::vector<OmplRunProperty>& properties) {
  std::size_t enums = 0;
  for (const OmplRunProperty& property : properties) enums += !property.enum_values.empty();
  o << enums << " enum types\n";
  for (const OmplRunProperty& property : properties) {
    if (property.enum_values.empty()) continue;
    o << property.name;
    for (const std::string& value : property.enum_values) o << "|" << value;
    o << "\n";
  }
}

void write_planner(std::ostringstream& o, const SuiteInfo& suite, const std::string& name,
                   const std::vector<RunRow>& rows,
                   const std::vector<OmplRunProperty>& properties) {
  const ScorerSpec* spec = nullptr;
  for (const ScorerSpec& scorer : suite.scorers)
    if (name == scorer.label || name.rfind(scorer.label + "_", 0) == 0) spec = &scorer;
  o << name << "\n";
  o << "2 common properties\n";
  o << "scorer.type = " << (spec ? to_string(spec->kind) : "") << "\n";
  o << "scorer.weights = "
    << (spec && !spec->weights_path.empty()
            ? std::filesystem::path(spec->weights_path).filename().string()
            : "none")
    << "\n";
  o << properties.size() << " properties for each run\n";
  for (const OmplRunProperty& property : properties)
    o << property.name << " " << property.type << "\n";
  std::vector<const RunRow*> mine;
  for (const RunRow& row : rows)
    if (planner_name(suite, row.scorer, row.com_rule) == name) mine.push_back(&row);
  o << mine.size() << " runs\n";
  for (const RunRow* row : mine) {
    for (const OmplRunProperty& property : properties) o << property.value(*row) << "; ";
    o << "\n";
  }
  o << ".\n";
}

}  // namespace

std::vector<OmplRunProperty> ompl_run_properties(const std::vector<RunRow>& rows) {
  std::vector<OmplRunProperty> out;
  for (const Column& column : run_columns()) {
    if (column.ompl.name.empty()) continue;
    OmplRunProperty property{std::string(column.ompl.name), std::string(column.ompl.type), {}, {}};
    const bool is_enum = column.ompl.type == "ENUM";
    if (is_enum) property.enum_values = enum_values(column, rows);
    property.value = [get = column.get, values = property.enum_values, is_enum](const RunRow& row) {
      return ompl_value(get(row), is_enum, values);
    };
    out.push_back(std::move(property));
  }
  // OMPL's own property, not a column: whether the run reached the goal.
  out.push_back(
      {"solved", "BOOLEAN", {}, [](const RunRow& row) { return succeeded(row) ? "1" : "0"; }});
  return out;
}

std::string ompl_log(const SuiteInfo& suite, const std::vector<RunRow>& rows, double seconds) {
  std::ostringstream o;
  write_experiment(o, suite, rows, seconds);
  const std::vector<OmplRunProperty> properties = ompl_run_properties(rows);
  write_enum_types(o, properties);
  std::vector<std::string> planners;
  for (const ScorerSpec& scorer : suite.scorers)
    for (ComRule rule : suite.com_rules)
      planners.push_back(planner_name(suite, scorer.label, rule));
  o << planners.size() << " planners\n";
  for (const std::string& name : planners) write_planner(o, suite, name, rows, properties);
  return o.str();
}

}  // namespace footfall::bench
