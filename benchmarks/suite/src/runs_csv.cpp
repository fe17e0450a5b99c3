// runs.csv: one table of columns (name, type, the row's field, how a row
// writes it and how it is read back, its OMPL property) drives the header,
// the writer and the reader here, and, through run_columns.hpp, the OMPL
// log's per-run properties and Python's rows.
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <string>

#include "footfall/bench/outputs.hpp"
#include "footfall/bench/run_columns.hpp"
#include "footfall/error.hpp"

namespace footfall::bench {

namespace {

std::string fmt(double v, const char* format) {
  if (!std::isfinite(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

double parse_double(const std::string& s, const std::string& where) {
  if (s.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != s.size() || !std::isfinite(v))
    throw Error(where + ": " + quote_name(s) + " is not a number");
  return v;
}

long long parse_count(const std::string& s, const std::string& where) {
  std::size_t used = 0;
  long long v = 0;
  try {
    v = std::stoll(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (s.empty() || used != s.size() || v < 0)
    throw Error(where + ": " + quote_name(s) + " is not a count");
  return v;
}

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> v(1);
  for (char c : line) {
    if (c == sep)
      v.emplace_back();
    else
      v.back() += c;
  }
  return v;
}

// Each macro makes one Column from a RunRow field; the last two arguments
// are the column's OMPL property (name and type; "", "" for none).
// clang-format off
#define FOOTFALL_TEXT_COLUMN(field, ompl_name, ompl_type)                                  \
  Column{#field, ColumnType::kText,                                                        \
         [](const RunRow& r) -> ColumnValue { return r.field; },                           \
         [](const RunRow& r) { return r.field; },                                          \
         [](RunRow& r, const std::string& t, const std::string&) { r.field = t; },         \
         nullptr, false, {ompl_name, ompl_type}}
#define FOOTFALL_COUNT_COLUMN(field, ompl_name, ompl_type)                                 \
  Column{#field, ColumnType::kCount,                                                       \
         [](const RunRow& r) -> ColumnValue { return static_cast<std::uint64_t>(r.field); }, \
         [](const RunRow& r) { return std::to_string(r.field); },                          \
         [](RunRow& r, const std::string& t, const std::string& w) {                       \
           r.field = static_cast<decltype(r.field)>(parse_count(t, w));                    \
         },                                                                                \
         nullptr, false, {ompl_name, ompl_type}}
#define FOOTFALL_NUMBER_COLUMN(name, expr, format, timing, ompl_name, ompl_type)           \
  Column{name, ColumnType::kReal,                                                          \
         [](const RunRow& r) -> ColumnValue { return r.expr; },                            \
         [](const RunRow& r) { return fmt(r.expr, format); },                              \
         [](RunRow& r, const std::string& t, const std::string& w) {                       \
           r.expr = parse_double(t, w);                                                    \
         },                                                                                \
         nullptr, timing, {ompl_name, ompl_type}}
#define FOOTFALL_NAMED_COLUMN(field, to_text, from_text, all_names, ompl_name, ompl_type)  \
  Column{#field, ColumnType::kName,                                                        \
         [](const RunRow& r) -> ColumnValue { return std::string(to_text(r.field)); },     \
         [](const RunRow& r) { return std::string(to_text(r.field)); },                    \
         [](RunRow& r, const std::string& t, const std::string&) { r.field = from_text(t); }, \
         all_names, false, {ompl_name, ompl_type}}

const std::array<Column, 28> kColumns{{
    FOOTFALL_COUNT_COLUMN(run_id, "run_id", "INTEGER"),
    FOOTFALL_TEXT_COLUMN(suite, "", ""),
    FOOTFALL_TEXT_COLUMN(terrain, "terrain", "VARCHAR(128)"),
    FOOTFALL_TEXT_COLUMN(kind, "kind", "ENUM"),
    FOOTFALL_NUMBER_COLUMN("difficulty", difficulty, "%.2f", false, "difficulty", "REAL"),
    FOOTFALL_TEXT_COLUMN(robot, "", ""),
    Column{"feasible", ColumnType::kFlag,
           [](const RunRow& r) -> ColumnValue { return r.feasible; },
           [](const RunRow& r) { return std::string(r.feasible ? "1" : "0"); },
           [](RunRow& r, const std::string& t, const std::string& w) {
             if (t != "0" && t != "1") throw Error(w + ": expected 0 or 1");
             r.feasible = t == "1";
           },
           nullptr, false, {"", ""}},
    FOOTFALL_COUNT_COLUMN(pair, "pair", "INTEGER"),
    FOOTFALL_NUMBER_COLUMN("start_x", start_goal.start.x(), "%.4f", false, "", ""),
    FOOTFALL_NUMBER_COLUMN("start_y", start_goal.start.y(), "%.4f", false, "", ""),
    FOOTFALL_NUMBER_COLUMN("start_yaw", start_goal.start.z(), "%.4f", false, "", ""),
    FOOTFALL_NUMBER_COLUMN("goal_x", start_goal.goal.x(), "%.4f", false, "", ""),
    FOOTFALL_NUMBER_COLUMN("goal_y", start_goal.goal.y(), "%.4f", false, "", ""),
    FOOTFALL_TEXT_COLUMN(scorer, "", ""),
    FOOTFALL_NAMED_COLUMN(com_rule, to_string, com_rule_from_string, com_rule_names, "", ""),
    FOOTFALL_COUNT_COLUMN(seed, "seed", "INTEGER"),
    FOOTFALL_NAMED_COLUMN(status, planners::to_string, planners::plan_status_from_string,
                          planners::plan_status_names, "status", "ENUM"),
    FOOTFALL_NAMED_COLUMN(cause, planners::to_string, planners::failure_cause_from_string,
                          planners::failure_cause_names, "cause", "ENUM"),
    FOOTFALL_COUNT_COLUMN(steps, "steps", "INTEGER"),
    FOOTFALL_NUMBER_COLUMN("distance_to_goal_m", distance_to_goal_m, "%.4f", false,
                           "distance_to_goal", "REAL"),
    FOOTFALL_NUMBER_COLUMN("body_path_m", body_path_m, "%.4f", false, "body_path_length", "REAL"),
    FOOTFALL_NUMBER_COLUMN("walked_m", walked_m, "%.4f", false, "solution_length", "REAL"),
    FOOTFALL_NUMBER_COLUMN("min_margin_m", min_margin_m, "%.6f", false, "min_margin", "REAL"),
    FOOTFALL_NUMBER_COLUMN("mean_margin_m", mean_margin_m, "%.6f", false, "mean_margin", "REAL"),
    FOOTFALL_NAMED_COLUMN(search, planners::to_string, planners::footstep_search_from_string,
                          planners::footstep_search_names, "search", "VARCHAR(16)"),
    FOOTFALL_COUNT_COLUMN(expansions, "expansions", "INTEGER"),
    FOOTFALL_NUMBER_COLUMN("time_total_s", time_total_s, "%.6f", true, "time", "REAL"),
    FOOTFALL_NUMBER_COLUMN("time_per_step_ms", time_per_step_ms, "%.5f", true, "time_per_step",
                           "REAL"),
}};
// clang-format on

#undef FOOTFALL_TEXT_COLUMN
#undef FOOTFALL_COUNT_COLUMN
#undef FOOTFALL_NUMBER_COLUMN
#undef FOOTFALL_NAMED_COLUMN

template <bool kTimingOnly>
std::vector<std::string_view> names() {
  std::vector<std::string_view> v;
  for (const Column& c : kColumns)
    if (!kTimingOnly || c.timing) v.push_back(c.name);
  return v;
}

}  // namespace

std::span<const Column> run_columns() { return kColumns; }

std::span<const std::string_view> csv_columns() {
  static const std::vector<std::string_view> all = names<false>();
  return all;
}

std::span<const std::string_view> timing_columns() {
  static const std::vector<std::string_view> timing = names<true>();
  return timing;
}

std::string runs_csv(const std::vector<RunRow>& rows) {
  std::string out;
  for (std::size_t i = 0; i < kColumns.size(); ++i) {
    if (i > 0) out += ',';
    out += kColumns[i].name;
  }
  out += '\n';
  for (const RunRow& r : rows) {
    for (std::size_t i = 0; i < kColumns.size(); ++i) {
      if (i > 0) out += ',';
      out += kColumns[i].write(r);
    }
    out += '\n';
  }
  return out;
}

std::vector<RunRow> parse_runs_csv(const std::string& text, const std::string& what) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw Error(what + ": empty");
  const std::vector<std::string_view> columns(csv_columns().begin(), csv_columns().end());
  const auto header = split(line, ',');
  if (!std::equal(header.begin(), header.end(), columns.begin(), columns.end()))
    throw Error(what + ": line 1: the header is not footfall's runs.csv header");
  std::vector<RunRow> rows;
  for (int n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    const auto f = split(line, ',');
    const std::string where = what + ": line " + std::to_string(n);
    if (f.size() != kColumns.size())
      throw Error(where + ": " + std::to_string(f.size()) + " fields, expected " +
                  std::to_string(kColumns.size()));
    RunRow r;
    for (std::size_t i = 0; i < kColumns.size(); ++i) {
      const std::string column_where = where + ", " + std::string(kColumns[i].name);
      try {
        kColumns[i].read(r, f[i], column_where);
      } catch (const Error& e) {
        const std::string m = e.what();
        throw Error(m.rfind(what, 0) == 0 ? m : column_where + ": " + m);
      }
    }
    rows.push_back(std::move(r));
  }
  return rows;
}

}  // namespace footfall::bench
