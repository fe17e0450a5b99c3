// runs.csv: one table of columns (name, how a row writes it, how it is read
// back) drives the header, the writer and the reader.
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <string>

#include "footfall/bench/outputs.hpp"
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

/// One column: its header, the row's field as text, and the field from text
/// (`where` names the line and column in errors).
struct Column {
  std::string_view name;
  std::string (*write)(const RunRow&);
  void (*read)(RunRow&, const std::string& text, const std::string& where);
  bool timing{false};
};

#define FOOTFALL_TEXT_COLUMN(field)                                                          \
  Column {                                                                                   \
#field, [](const RunRow& r) { return r.field; }, [](RunRow & r, const std::string& t,    \
                                                        const std::string&) { r.field = t; } \
  }
#define FOOTFALL_COUNT_COLUMN(field, type)                                           \
  Column {                                                                           \
#field, [](const RunRow& r) { return std::to_string(r.field); },                   \
        [](RunRow& r, const std::string& t, const std::string& w) {                    \
          r.field = static_cast<type>(parse_count(t, w));                              \
        } \
  }
#define FOOTFALL_NUMBER_COLUMN(name, expr, format, timing)          \
  Column {                                                          \
    name, [](const RunRow& r) { return fmt(r.expr, format); },      \
        [](RunRow& r, const std::string& t, const std::string& w) { \
          r.expr = parse_double(t, w);                              \
        },                                                          \
        timing                                                      \
  }
#define FOOTFALL_NAMED_COLUMN(field, to_text, from_text)                                              \
  Column {                                                                                            \
#field,                                                                                           \
        [](const RunRow&                                                                              \
               r) { return std::string(to_text(r.field)); },                                          \
                                                          [](RunRow & r, const std::string& t,        \
                                                             const std::                              \
                                                                 string&) { r.field =                 \
                                                                                from_text(t); } \
  }

const std::array<Column, 28> kColumns{{
    FOOTFALL_COUNT_COLUMN(run_id, std::size_t),
    FOOTFALL_TEXT_COLUMN(suite),
    FOOTFALL_TEXT_COLUMN(terrain),
    FOOTFALL_TEXT_COLUMN(kind),
    FOOTFALL_NUMBER_COLUMN("difficulty", difficulty, "%.2f", false),
    FOOTFALL_TEXT_COLUMN(robot),
    Column{"feasible", [](const RunRow& r) { return std::string(r.feasible ? "1" : "0"); },
           [](RunRow& r, const std::string& t, const std::string& w) {
             if (t != "0" && t != "1") throw Error(w + ": expected 0 or 1");
             r.feasible = t == "1";
           }},
    FOOTFALL_COUNT_COLUMN(pair, int),
    FOOTFALL_NUMBER_COLUMN("start_x", start_goal.start.x(), "%.4f", false),
    FOOTFALL_NUMBER_COLUMN("start_y", start_goal.start.y(), "%.4f", false),
    FOOTFALL_NUMBER_COLUMN("start_yaw", start_goal.start.z(), "%.4f", false),
    FOOTFALL_NUMBER_COLUMN("goal_x", start_goal.goal.x(), "%.4f", false),
    FOOTFALL_NUMBER_COLUMN("goal_y", start_goal.goal.y(), "%.4f", false),
    FOOTFALL_TEXT_COLUMN(scorer),
    FOOTFALL_NAMED_COLUMN(com_rule, to_string, com_rule_from_string),
    FOOTFALL_COUNT_COLUMN(seed, std::uint64_t),
    FOOTFALL_NAMED_COLUMN(status, planners::to_string, planners::plan_status_from_string),
    FOOTFALL_NAMED_COLUMN(cause, planners::to_string, planners::failure_cause_from_string),
    FOOTFALL_COUNT_COLUMN(steps, int),
    FOOTFALL_NUMBER_COLUMN("distance_to_goal_m", distance_to_goal_m, "%.4f", false),
    FOOTFALL_NUMBER_COLUMN("body_path_m", body_path_m, "%.4f", false),
    FOOTFALL_NUMBER_COLUMN("walked_m", walked_m, "%.4f", false),
    FOOTFALL_NUMBER_COLUMN("min_margin_m", min_margin_m, "%.6f", false),
    FOOTFALL_NUMBER_COLUMN("mean_margin_m", mean_margin_m, "%.6f", false),
    FOOTFALL_NAMED_COLUMN(search, planners::to_string, planners::footstep_search_from_string),
    FOOTFALL_COUNT_COLUMN(expansions, int),
    FOOTFALL_NUMBER_COLUMN("time_total_s", time_total_s, "%.6f", true),
    FOOTFALL_NUMBER_COLUMN("time_per_step_ms", time_per_step_ms, "%.5f", true),
}};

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
