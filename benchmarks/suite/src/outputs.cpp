// runs.csv, summary.md, ompl.log, bench.json and the plots; merging shards.

#include "footfall/bench/outputs.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <variant>

#include "charts.hpp"
#include "footfall/bench/run_columns.hpp"
#include "footfall/bench/stats.hpp"
#include "footfall/error.hpp"
#include "footfall/io/atomic_file.hpp"
#include "footfall/versions.hpp"
#include "report.hpp"

namespace footfall::bench {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using planners::FailureCause;
using planners::PlanStatus;

std::string fmt(double v, const char* format) {
  if (!std::isfinite(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

bool ok(const RunRow& r) { return r.status == PlanStatus::kSuccess; }

/// FNV-1a, 64 bits, as 16 hex digits: tells whether an input changed.
std::string content_hash(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

/// Kinds and scorers in the order they first appear.
std::vector<std::string> kinds_of(const std::vector<RunRow>& rows) {
  std::vector<std::string> v;
  for (const RunRow& r : rows)
    if (std::find(v.begin(), v.end(), r.kind) == v.end()) v.push_back(r.kind);
  return v;
}

std::vector<std::string> labels_of(const SuiteInfo& s) {
  std::vector<std::string> v;
  for (const ScorerSpec& k : s.scorers) v.push_back(k.label);
  return v;
}

/// The suite's charts: file name, alt text in the summary, drawing. The one
/// list the summary, report.html, the writer and is_output_file read.
struct ChartFile {
  std::string_view file, alt;
  std::string (*draw)(const SuiteInfo&, const std::vector<RunRow>&);
};
constexpr std::array<ChartFile, 4> kCharts{{
    {"success.png", "success rate", success_plot_png},
    {"margin.png", "min margin", margin_plot_png},
    {"time_per_plan.png", "time per plan", time_plot_png},
    {"steps_per_metre.png", "steps per metre", steps_per_metre_plot_png},
}};
constexpr std::string_view kReportFile = "report.html";

struct Cell {
  int n{0}, successes{0};
  std::vector<double> steps, min_margin, mean_margin, time_ms, per_step_ms;
  std::vector<double> steps_per_m;  ///< of the successes: steps per metre of body path
};

/// Rows grouped by (kind, scorer); kind "all" collects every row.
std::map<std::pair<std::string, std::string>, Cell> cells(const std::vector<RunRow>& rows) {
  std::map<std::pair<std::string, std::string>, Cell> m;
  for (const RunRow& r : rows)
    for (const std::string& kind : {r.kind, std::string("all")}) {
      Cell& c = m[{kind, r.scorer}];
      ++c.n;
      if (ok(r)) {
        ++c.successes;
        c.steps.push_back(r.steps);
        if (r.body_path_m > 0.0) c.steps_per_m.push_back(r.steps / r.body_path_m);
      }
      if (r.steps > 0 && std::isfinite(r.min_margin_m)) {
        c.min_margin.push_back(r.min_margin_m);
        c.mean_margin.push_back(r.mean_margin_m);
      }
      c.time_ms.push_back(1e3 * r.time_total_s);
      if (r.steps > 0) c.per_step_ms.push_back(r.time_per_step_ms);
    }
  return m;
}

std::string percent_ci(const Cell& c) {
  const Interval i = wilson_interval(c.successes, c.n);
  char buf[80];
  std::snprintf(buf, sizeof buf, "%.0f %% [%.0f, %.0f]", c.n ? 100.0 * c.successes / c.n : 0.0,
                100.0 * i.low, 100.0 * i.high);
  return buf;
}

std::string or_dash(double v, const char* format) {
  const std::string s = fmt(v, format);
  return s.empty() ? "–" : s;
}

}  // namespace

SuiteInfo SuiteInfo::of(const Suite& s) {
  SuiteInfo i;
  i.name = s.name;
  i.path = s.path;
  i.text = s.text;
  i.scorers = s.scorers;
  i.compare = s.compare;
  i.com_rules = s.com_rules;
  i.seeds = s.seeds;
  i.max_steps = s.max_steps;
  i.max_time_s = s.max_time_s;
  i.lookahead_steps = s.lookahead_steps;
  i.body_path_planner = s.body_path_planner;
  i.total_runs = s.run_count();
  i.inputs.emplace_back("suite text", content_hash(s.text));
  for (const ScorerSpec& k : s.scorers)
    if (!k.weights_path.empty())
      i.inputs.emplace_back(
          "weights file of scorer '" + k.label + "'",
          content_hash(io::read_file(k.weights_path, "weights file", io::kMaxSmallInputBytes)));
  for (const TerrainCase& t : s.terrains) {
    if (t.file.empty()) continue;
    try {
      i.inputs.emplace_back("file of terrain '" + t.name + "'",
                            content_hash(io::read_file(t.file, "terrain file")));
    } catch (const Error& e) {
      throw Error("terrain '" + t.name + "': " + e.what());
    }
  }
  return i;
}

// ---- summary -------------------------------------------------------------------

std::string success_table(const SuiteInfo& s, const std::vector<RunRow>& rows) {
  const auto m = cells(rows);
  const auto labels = labels_of(s);
  std::string out = "| kind | runs per scorer |";
  for (const auto& l : labels) out += " " + l + " |";
  out += "\n|---|---|";
  for (std::size_t k = 0; k < labels.size(); ++k) out += "---|";
  out += "\n";
  auto kinds = kinds_of(rows);
  kinds.push_back("all");
  for (const auto& kind : kinds) {
    const bool all = kind == "all";
    out += "| " + std::string(all ? "**all**" : kind) + " |";
    int n = 0;
    for (const auto& l : labels)
      if (auto it = m.find({kind, l}); it != m.end()) n = std::max(n, it->second.n);
    out.append(" ").append(std::to_string(n)).append(" |");
    for (const auto& l : labels) {
      const auto it = m.find({kind, l});
      out.append(" ")
          .append(it == m.end() ? std::string("–") : percent_ci(it->second))
          .append(" |");
    }
    out += "\n";
  }
  return out;
}

/// Runs on terrains that are infeasible by construction, per kind and scorer:
/// how many the planner refused (any status but success) and how many it
/// wrongly planned. Empty when every terrain is feasible.
std::string refused_table(const SuiteInfo& s, const std::vector<RunRow>& rows) {
  std::map<std::pair<std::string, std::string>, std::pair<int, int>> m;  // → (runs, refused)
  std::vector<std::string> kinds;
  for (const RunRow& r : rows) {
    if (r.feasible) continue;
    if (std::find(kinds.begin(), kinds.end(), r.kind) == kinds.end()) kinds.push_back(r.kind);
    auto& c = m[{r.kind, r.scorer}];
    ++c.first;
    c.second += !ok(r);
  }
  if (m.empty()) return "";
  std::ostringstream o;
  o << "## Infeasible by construction: refused\n\n"
       "No plan exists on these terrains (docs/terrain.md); each run should be refused. "
       "Refused / runs, and the runs that wrongly reached the goal.\n\n"
       "| kind | scorer | refused | wrongly planned |\n|---|---|---|---|\n";
  for (const auto& kind : kinds)
    for (const auto& l : labels_of(s))
      if (auto it = m.find({kind, l}); it != m.end())
        o << "| " << kind << " | " << l << " | " << it->second.second << "/" << it->second.first
          << " | " << it->second.first - it->second.second << " |\n";
  o << "\n";
  return o.str();
}

std::string summary_markdown(const SuiteInfo& s, const std::vector<RunRow>& rows,
                             const std::vector<std::string>& pictures, double seconds,
                             int threads) {
  const auto m = cells(rows);
  const auto labels = labels_of(s);
  auto kinds = kinds_of(rows);
  std::ostringstream o;
  o << "# Suite `" << s.name << "`: " << rows.size() << " runs\n\n";
  o << "footfall " << footfall::version() << "; " << s.scorers.size() << " scorers";
  if (!s.path.empty()) o << "; suite file `" << fs::path(s.path).filename().string() << "`";
  char buf[200];
  std::snprintf(
      buf, sizeof buf, "; step budget %d; lookahead %d; body paths %s; %.1f s on %d thread%s.\n\n",
      s.max_steps, s.lookahead_steps, std::string(planners::to_string(s.body_path_planner)).c_str(),
      seconds, threads, threads == 1 ? "" : "s");
  o << buf;
  o << "## Success rate per terrain kind and scorer\n\n"
       "Success: the COM ends within the goal tolerance. In brackets: the 95 % Wilson score "
       "interval.\n\n"
    << success_table(s, rows) << "\n"
    << refused_table(s, rows);

  o << "## Medians per kind and scorer\n\n"
       "Steps: of the successful runs. Margins: the smallest and the mean margin of each run "
       "that took a step [mm]. Time: planning time per run [ms] and per step [ms].\n\n"
       "| kind | scorer | success | median steps | min margin | mean margin | time per run | "
       "time per step |\n|---|---|---|---|---|---|---|---|\n";
  kinds.push_back("all");
  for (const auto& kind : kinds)
    for (const auto& l : labels) {
      const auto it = m.find({kind, l});
      if (it == m.end()) continue;
      const Cell& c = it->second;
      o << "| " << kind << " | " << l << " | " << c.successes << "/" << c.n << " | "
        << or_dash(median(c.steps), "%.0f") << " | " << or_dash(1e3 * median(c.min_margin), "%.1f")
        << " | " << or_dash(1e3 * median(c.mean_margin), "%.1f") << " | "
        << or_dash(median(c.time_ms), "%.1f") << " | " << or_dash(median(c.per_step_ms), "%.3f")
        << " |\n";
    }
  o << "\n";

  if (s.compare) {
    const auto& [a, b] = *s.compare;
    o << "## " << a << " − " << b << ", paired\n\n"
      << "Runs are paired by terrain, start–goal pair, COM rule and seed. Success: the "
         "difference in success rate [percentage points] with the exact McNemar test on the "
         "pairs where one succeeded and the other did not. Margin: the median difference of the "
         "mean margin where both succeeded [mm], with the sign test.\n\n"
         "| kind | pairs | only "
      << a << " | only " << b
      << " | Δ success | McNemar p | both succeed | median Δ mean margin | sign test p |\n"
         "|---|---|---|---|---|---|---|---|---|\n";
    // key → (a row, b row)
    std::map<std::tuple<std::string, int, int, std::uint64_t>,
             std::pair<const RunRow*, const RunRow*>>
        pairs;
    for (const RunRow& r : rows) {
      auto& p = pairs[{r.terrain, r.pair, static_cast<int>(r.com_rule), r.seed}];
      if (r.scorer == a) p.first = &r;
      if (r.scorer == b) p.second = &r;
    }
    for (const auto& kind : kinds) {
      int n = 0, only_a = 0, only_b = 0, a_ok = 0, b_ok = 0, pos = 0, neg = 0;
      std::vector<double> diff;
      for (const auto& [key, p] : pairs) {
        if (!p.first || !p.second) continue;
        if (kind != "all" && p.first->kind != kind) continue;
        ++n;
        a_ok += ok(*p.first);
        b_ok += ok(*p.second);
        if (ok(*p.first) && !ok(*p.second)) ++only_a;
        if (!ok(*p.first) && ok(*p.second)) ++only_b;
        if (ok(*p.first) && ok(*p.second)) {
          const double d = p.first->mean_margin_m - p.second->mean_margin_m;
          diff.push_back(d);
          pos += d > 0.0;
          neg += d < 0.0;
        }
      }
      if (n == 0) continue;
      std::snprintf(buf, sizeof buf, "| %s | %d | %d | %d | %+.0f | %.3g | %zu | %s | %s |\n",
                    kind == "all" ? "**all**" : kind.c_str(), n, only_a, only_b,
                    100.0 * (a_ok - b_ok) / n, binomial_two_sided_p(only_a, only_a + only_b),
                    diff.size(), or_dash(1e3 * median(diff), "%+.1f").c_str(),
                    diff.empty() ? "–" : fmt(binomial_two_sided_p(pos, pos + neg), "%.3g").c_str());
      o << buf;
    }
    o << "\n";
  }

  o << "## Why runs did not succeed\n\n| scorer |";
  std::vector<FailureCause> causes;
  for (int c = 1; c < planners::kFailureCauseCount; ++c)
    causes.push_back(static_cast<FailureCause>(c));
  for (FailureCause c : causes) o << " " << planners::to_string(c) << " |";
  o << "\n|---|";
  for (std::size_t c = 0; c < causes.size(); ++c) o << "---|";
  o << "\n";
  for (const auto& l : labels) {
    o << "| " << l << " |";
    for (FailureCause c : causes) {
      int n = 0;
      for (const RunRow& r : rows) n += r.scorer == l && r.cause == c;
      o << " " << n << " |";
    }
    o << "\n";
  }
  o << "\nno_progress is the planner's \"stuck\" without a masked leg: the body did not move "
       "1 cm further along its path in the suite's max_steps_without_progress steps.\n\n";

  o << "## Pictures\n\n";
  for (const ChartFile& c : kCharts) o << "![" << c.alt << "](" << c.file << ")\n\n";
  for (const std::string& p : pictures) o << "![" << p << "](" << p << ")\n";
  o << "\nThe plans show terrain height (colour), the body path (white), footsteps per leg "
       "(LF red, RF blue, LH orange, RH cyan), the COM track (black) and every tenth support "
       "triangle (grey).\n";
  return o.str();
}

// ---- OMPL's benchmark log --------------------------------------------------------

std::vector<OmplRunProperty> ompl_run_properties(const std::vector<RunRow>& rows) {
  std::vector<OmplRunProperty> out;
  for (const Column& c : run_columns()) {
    if (c.ompl.name.empty()) continue;
    OmplRunProperty p{std::string(c.ompl.name), std::string(c.ompl.type), {}, {}};
    const bool is_enum = c.ompl.type == "ENUM";
    if (is_enum && c.names)
      for (std::string_view n : c.names()) p.enum_values.emplace_back(n);
    else if (is_enum)
      for (const RunRow& r : rows) {
        const std::string v = std::get<std::string>(c.get(r));
        if (std::find(p.enum_values.begin(), p.enum_values.end(), v) == p.enum_values.end())
          p.enum_values.push_back(v);
      }
    p.value = [get = c.get, values = p.enum_values, is_enum](const RunRow& r) -> std::string {
      const ColumnValue v = get(r);
      if (is_enum) {
        const auto& text = std::get<std::string>(v);
        return std::to_string(std::find(values.begin(), values.end(), text) - values.begin());
      }
      if (const auto* d = std::get_if<double>(&v))
        return std::isfinite(*d) ? fmt(*d, "%.9g") : std::string("nan");
      if (const auto* n = std::get_if<std::uint64_t>(&v)) return std::to_string(*n);
      if (const auto* b = std::get_if<bool>(&v)) return *b ? "1" : "0";
      return std::get<std::string>(v);
    };
    out.push_back(std::move(p));
  }
  // OMPL's own property, not a column: whether the run reached the goal.
  out.push_back({"solved", "BOOLEAN", {}, [](const RunRow& r) { return ok(r) ? "1" : "0"; }});
  return out;
}

std::string ompl_log(const SuiteInfo& s, const std::vector<RunRow>& rows, double seconds) {
  std::ostringstream o;
  char host[256] = "unknown";
  if (::gethostname(host, sizeof host - 1) != 0) std::snprintf(host, sizeof host, "unknown");
  host[sizeof host - 1] = '\0';
  const std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M:%S", std::gmtime(&now));
  std::vector<std::string> terrains;
  for (const RunRow& r : rows)
    if (std::find(terrains.begin(), terrains.end(), r.terrain) == terrains.end())
      terrains.push_back(r.terrain);

  o << "footfall version " << footfall::version() << "\n";
  o << "Experiment " << s.name << "\n";
  o << "3 experiment properties\n";
  o << "suite_runs INTEGER = " << s.total_runs << "\n";
  o << "terrains INTEGER = " << terrains.size() << "\n";
  o << "max_steps INTEGER = " << s.max_steps << "\n";
  o << "Running on " << host << "\n";
  o << "Starting at " << date << "\n";
  o << "<<<|\n" << s.text << (s.text.empty() || s.text.back() != '\n' ? "\n" : "") << "|>>>\n";
  o << "<<<|\n";
  std::ifstream cpu("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpu, line))
    if (line.rfind("model name", 0) == 0) {
      o << line << "\n";
      break;
    }
  o << "|>>>\n";
  o << (s.seeds.empty() ? 0 : s.seeds.front()) << " is the random seed\n";
  o << s.max_time_s << " seconds per run\n";
  o << "0 MB per run\n";
  // Runs per planner: the same for every planner in a complete suite.
  std::map<std::string, int> per_planner;
  const bool many_com = s.com_rules.size() > 1;
  const auto planner_of = [&](const RunRow& r) {
    return many_com ? r.scorer + "_" + std::string(to_string(r.com_rule)) : r.scorer;
  };
  for (const RunRow& r : rows) ++per_planner[planner_of(r)];
  o << (per_planner.empty() ? 0 : per_planner.begin()->second) << " runs per planner\n";
  o << seconds << " seconds spent to collect the data\n";
  const std::vector<OmplRunProperty> properties = ompl_run_properties(rows);
  std::size_t enums = 0;
  for (const OmplRunProperty& p : properties) enums += !p.enum_values.empty();
  o << enums << " enum types\n";
  for (const OmplRunProperty& p : properties) {
    if (p.enum_values.empty()) continue;
    o << p.name;
    for (const std::string& v : p.enum_values) o << "|" << v;
    o << "\n";
  }

  std::vector<std::string> planners;
  for (const ScorerSpec& sc : s.scorers)
    for (ComRule c : s.com_rules)
      planners.push_back(many_com ? sc.label + "_" + std::string(to_string(c)) : sc.label);
  o << planners.size() << " planners\n";
  for (const std::string& name : planners) {
    const ScorerSpec* spec = nullptr;
    for (const ScorerSpec& sc : s.scorers)
      if (name == sc.label || name.rfind(sc.label + "_", 0) == 0) spec = &sc;
    o << name << "\n";
    o << "2 common properties\n";
    o << "scorer.type = " << (spec ? to_string(spec->kind) : "") << "\n";
    o << "scorer.weights = "
      << (spec && !spec->weights_path.empty() ? fs::path(spec->weights_path).filename().string()
                                              : "none")
      << "\n";
    o << properties.size() << " properties for each run\n";
    for (const OmplRunProperty& p : properties) o << p.name << " " << p.type << "\n";
    std::vector<const RunRow*> mine;
    for (const RunRow& r : rows)
      if (planner_of(r) == name) mine.push_back(&r);
    o << mine.size() << " runs\n";
    for (const RunRow* r : mine) {
      for (const OmplRunProperty& p : properties) o << p.value(*r) << "; ";
      o << "\n";
    }
    o << ".\n";
  }
  return o.str();
}

// ---- plots -----------------------------------------------------------------------

namespace {

/// A chart of one cell per kind (then "all") × scorer, from the summary's cells.
charts::Chart chart_of(const SuiteInfo& s, const std::vector<RunRow>& rows,
                       const std::function<charts::Range(const Cell&)>& range) {
  charts::Chart c;
  c.groups = kinds_of(rows);
  c.groups.push_back("all");
  c.series = labels_of(s);
  const auto m = cells(rows);
  const charts::Range none{NAN, NAN, NAN, NAN, NAN};
  for (const auto& kind : c.groups) {
    c.values.emplace_back();
    for (const auto& l : c.series) {
      const auto it = m.find({kind, l});
      c.values.back().push_back(it == m.end() ? none : range(it->second));
    }
  }
  return c;
}

/// Median, quartiles and range of `v` × `scale`; NaN for none.
charts::Range spread(const std::vector<double>& v, double scale) {
  if (v.empty()) return {NAN, NAN, NAN, NAN, NAN};
  return {scale * *std::min_element(v.begin(), v.end()), scale * quantile(v, 0.25),
          scale * median(v), scale * quantile(v, 0.75),
          scale * *std::max_element(v.begin(), v.end())};
}

constexpr const char* kBoxes = "box: quartiles; line: median; whiskers: smallest to largest";

}  // namespace

std::string success_plot_png(const SuiteInfo& s, const std::vector<RunRow>& rows) {
  charts::Chart c = chart_of(s, rows, [](const Cell& cell) {
    if (cell.n == 0) return charts::Range{NAN, NAN, NAN, NAN, NAN};
    const Interval i = wilson_interval(cell.successes, cell.n);
    const double rate = 100.0 * cell.successes / cell.n;
    return charts::Range{100.0 * i.low, rate, rate, rate, 100.0 * i.high};
  });
  c.title = "Success rate per terrain kind and scorer, suite " + s.name;
  c.subtitle = "bar: runs that reached the goal; whisker: the 95 % Wilson score interval";
  c.y_label = "success [%]";
  c.style = charts::Style::kBars;
  c.y_min = 0.0;
  c.y_max = 100.0;
  return charts::chart_png(c);
}

std::string margin_plot_png(const SuiteInfo& s, const std::vector<RunRow>& rows) {
  charts::Chart c =
      chart_of(s, rows, [](const Cell& cell) { return spread(cell.min_margin, 1e3); });
  c.title = "Smallest stability margin of each run, suite " + s.name;
  c.subtitle = std::string("runs that took a step; ") + kBoxes;
  c.y_label = "min margin [mm]";
  c.style = charts::Style::kBoxes;
  return charts::chart_png(c);
}

std::string time_plot_png(const SuiteInfo& s, const std::vector<RunRow>& rows) {
  charts::Chart c = chart_of(s, rows, [](const Cell& cell) { return spread(cell.time_ms, 1.0); });
  c.title = "Planning time per run, suite " + s.name;
  c.subtitle = std::string("every run; ") + kBoxes + "; log scale";
  c.y_label = "time per plan [ms]";
  c.style = charts::Style::kBoxes;
  c.log_y = true;
  return charts::chart_png(c);
}

std::string steps_per_metre_plot_png(const SuiteInfo& s, const std::vector<RunRow>& rows) {
  charts::Chart c =
      chart_of(s, rows, [](const Cell& cell) { return spread(cell.steps_per_m, 1.0); });
  c.title = "Steps per metre of body path, suite " + s.name;
  c.subtitle = std::string("successful runs; ") + kBoxes;
  c.y_label = "steps per metre [1/m]";
  c.style = charts::Style::kBoxes;
  return charts::chart_png(c);
}

// ---- writing and merging -----------------------------------------------------------

namespace {

constexpr std::string_view kRunsFile = "runs.csv";
constexpr std::string_view kPartialRunsFile = "runs.partial.csv";

json info_json(const SuiteInfo& s, const Shard& shard, int threads, double seconds,
               std::size_t rows, const std::vector<std::string>& pictures, bool complete) {
  json scorers = json::array();
  for (const ScorerSpec& k : s.scorers)
    scorers.push_back(
        {{"name", k.label}, {"type", std::string(to_string(k.kind))}, {"weights", k.weights_path}});
  json com = json::array();
  for (ComRule c : s.com_rules) com.push_back(std::string(to_string(c)));
  json inputs = json::object();
  for (const auto& [what, hash] : s.inputs) inputs[what] = hash;
  return {{"format", "footfall.bench"},
          {"version", 1},
          {"footfall_version", std::string(footfall::version())},
          {"complete", complete},
          {"runs_file", complete ? kRunsFile : kPartialRunsFile},
          {"suite", s.name},
          {"suite_file", s.path},
          {"suite_text", s.text},
          {"inputs", inputs},
          {"scorers", scorers},
          {"compare", s.compare ? json::array({s.compare->first, s.compare->second}) : json()},
          {"com_rules", com},
          {"seeds", s.seeds},
          {"max_steps", s.max_steps},
          {"max_time_s", s.max_time_s},
          {"lookahead_steps", s.lookahead_steps},
          {"body_path_planner", std::string(planners::to_string(s.body_path_planner))},
          {"total_runs", s.total_runs},
          {"shard", {shard.index, shard.count}},
          {"threads", threads},
          {"seconds", seconds},
          {"runs", rows},
          {"pictures", pictures}};
}

/// The folder itself or, when it does not exist yet, its nearest existing ancestor.
fs::path existing_ancestor(const fs::path& dir) {
  fs::path p = fs::absolute(dir);
  std::error_code ec;
  while (!fs::exists(p, ec) && p.has_parent_path() && p.parent_path() != p) p = p.parent_path();
  return p;
}

/// `/`, a top-level system folder (or its merged-/usr twin) or anything
/// under /proc or /sys.
bool is_system_folder(const fs::path& p) {
  static const std::set<std::string> kSystem = {"/",    "/bin",     "/boot",    "/dev",
                                                "/etc", "/proc",    "/sbin",    "/sys",
                                                "/usr", "/usr/bin", "/usr/sbin"};
  const std::string s = p.lexically_normal().string();
  const std::string t = s.size() > 1 && s.back() == '/' ? s.substr(0, s.size() - 1) : s;
  const fs::path q(t);
  const bool lib = q.filename().string().rfind("lib", 0) == 0 &&
                   (q.parent_path() == "/" || q.parent_path() == "/usr");
  return kSystem.contains(t) || lib || t.rfind("/proc/", 0) == 0 || t.rfind("/sys/", 0) == 0;
}

/// The folder a path names, symlinks resolved, without a trailing separator.
fs::path folder_path(const std::string& dir) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(dir), ec);
  if (ec) p = fs::absolute(dir).lexically_normal();
  while (p.filename().empty() && p.has_parent_path() && p.parent_path() != p) p = p.parent_path();
  return p;
}

bool is_nonempty_folder(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(dir, ec) && !fs::is_empty(dir, ec);
}

/// A new, empty folder `<target><infix>XXXXXX` beside `target`.
fs::path make_sibling(const fs::path& target, std::string_view infix) {
  static constexpr char kChars[] = "abcdefghijklmnopqrstuvwxyz0123456789";
  std::random_device rd;
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::string name = target.filename().string() + std::string(infix);
    for (int k = 0; k < 6; ++k) name += kChars[rd() % (sizeof kChars - 1)];
    const fs::path p = target.parent_path() / name;
    if (::mkdir(p.c_str(), 0777) == 0) return p;
    if (errno != EEXIST)
      throw Error("output folder " + quote_name(target.string()) + ": cannot create " +
                  quote_name(p.string()) + ": " + std::strerror(errno));
  }
  throw Error("output folder " + quote_name(target.string()) + ": no free temporary name");
}

/// Moves the named entries from one folder to another (same file system).
void move_entries(const fs::path& from, const fs::path& to, const std::vector<std::string>& names) {
  for (const std::string& n : names) fs::rename(from / n, to / n);
}

/// Removes what footfall wrote in a replaced folder, then the folder if that
/// left it empty (anything else in it stays).
void remove_old_outputs(const fs::path& old) {
  std::error_code ec;
  std::vector<fs::path> ours;
  for (const auto& e : fs::directory_iterator(old, ec))
    if (is_output_file(e.path().filename().string()) && !e.is_directory(ec))
      ours.push_back(e.path());
  for (const fs::path& p : ours) fs::remove(p, ec);
  fs::remove(old, ec);  // fails, harmlessly, when something else is left
}

/// Everything but the plan pictures, into an existing folder.
void write_all(const std::string& dir, const SuiteInfo& s, const std::vector<RunRow>& in_rows,
               const std::vector<std::string>& pictures, const Shard& shard, int threads,
               double seconds) {
  const std::string csv = runs_csv(in_rows);
  // Everything else is computed from the rows as runs.csv holds them, so a
  // merge of shards writes what one unsharded run writes.
  const std::vector<RunRow> rows = parse_runs_csv(csv, "runs.csv");
  const fs::path d(dir);
  io::write_file_atomic((d / kRunsFile).string(), csv);
  const std::string summary = summary_markdown(s, rows, pictures, seconds, threads);
  io::write_file_atomic((d / "summary.md").string(), summary);
  io::write_file_atomic((d / "ompl.log").string(), ompl_log(s, rows, seconds));
  for (const ChartFile& c : kCharts) io::write_file_atomic((d / c.file).string(), c.draw(s, rows));
  io::write_file_atomic((d / kReportFile).string(),
                        report_html(s.name, summary, [&](const std::string& file) {
                          return io::read_file((d / file).string(), "bench picture");
                        }));
  io::write_file_atomic(
      (d / "bench.json").string(),
      info_json(s, shard, threads, seconds, rows.size(), pictures, true).dump(1) + "\n");
}

/// The pictures of a result, written into `dir`; their names sorted, as a merge lists them.
std::vector<std::string> write_pictures(const std::string& dir, const BenchResult& r) {
  std::vector<std::string> pictures;
  for (const Picture& p : r.pictures) {
    io::write_file_atomic((fs::path(dir) / p.file).string(), p.png);
    pictures.push_back(p.file);
  }
  std::sort(pictures.begin(), pictures.end());
  return pictures;
}

json read_bench_json(const fs::path& dir, const std::string& what) {
  const std::string info_path = (dir / "bench.json").string();
  try {
    return json::parse(io::read_file(info_path, "bench output", io::kMaxSmallInputBytes));
  } catch (const json::exception& e) {
    throw Error(what + ": '" + info_path + "' is not valid JSON (" + e.what() + ")");
  } catch (const Error&) {
    throw Error(what + ": '" + dir.string() + "' holds no bench.json (not a bench output folder)");
  }
}

}  // namespace

bool is_output_file(std::string_view name) {
  static constexpr std::array<std::string_view, 6> kFiles = {
      kRunsFile, kPartialRunsFile, "summary.md", "ompl.log", "bench.json", kReportFile};
  const auto is = [&](std::string_view f) {
    // Or a temporary name of io::write_file_atomic left by a killed write.
    return name == f || (name.starts_with(f) && name.substr(f.size()).starts_with(".tmp."));
  };
  if (std::any_of(kFiles.begin(), kFiles.end(), is)) return true;
  if (std::any_of(kCharts.begin(), kCharts.end(), [&](const ChartFile& c) { return is(c.file); }))
    return true;
  return is_picture_name(name) || (name.find(".png.tmp.") != std::string_view::npos &&
                                   is_picture_name(name.substr(0, name.find(".png.tmp.") + 4)));
}

bool is_output_folder(const std::string& dir) {
  const fs::path info = fs::path(dir) / "bench.json";
  if (!io::regular_file_problem(info.string()).empty()) return false;
  try {
    const json j =
        json::parse(io::read_file(info.string(), "bench output", io::kMaxSmallInputBytes));
    return j.is_object() && j.value("format", std::string()) == "footfall.bench";
  } catch (const std::exception&) {
    return false;
  }
}

void write_folder_atomic(const std::string& dir,
                         const std::function<void(const std::string& tmp_dir)>& fill) {
  const fs::path target = folder_path(dir);
  const std::string name = "output folder " + quote_name(dir);
  if (target == target.root_path()) throw Error(name + " is the root folder");
  std::error_code ec;
  fs::create_directories(target.parent_path(), ec);
  if (ec) throw Error(name + ": " + ec.message());
  const bool exists = fs::exists(target, ec);
  if (exists && !fs::is_directory(target, ec)) throw Error(name + " is a file, not a folder");
  const bool replace = is_nonempty_folder(target);
  if (replace && !is_output_folder(target.string()))
    throw Error(name + " holds files and no footfall bench.json; choose a new or empty folder");

  const fs::path tmp = make_sibling(target, ".tmp-");
  struct stat old_mode {};
  if (exists && ::stat(target.c_str(), &old_mode) == 0)
    ::chmod(tmp.c_str(), old_mode.st_mode & 07777);
  try {
    fill(tmp.string());
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
  const auto fail = [&](const std::string& what, int err) {
    fs::remove_all(tmp, ec);
    throw Error(name + ": " + what + ": " + std::strerror(err));
  };
  if (!replace) {  // missing or empty: rename(2) replaces an empty folder
    if (::rename(tmp.c_str(), target.c_str()) != 0)
      fail("cannot rename the new folder into place", errno);
    return;
  }
  // The user's own entries go into the new folder, so that no reader of the
  // new folder misses them.
  std::vector<std::string> theirs;
  for (const auto& e : fs::directory_iterator(target, ec))
    if (!is_output_file(e.path().filename().string()))
      theirs.push_back(e.path().filename().string());
  if (ec) fail("cannot list it", ec.value());
  try {
    move_entries(target, tmp, theirs);
  } catch (const fs::filesystem_error& e) {
    std::vector<std::string> back;
    for (const std::string& n : theirs)
      if (fs::exists(tmp / n, ec)) back.push_back(n);
    move_entries(tmp, target, back);
    fail("cannot move its other files into the new folder", e.code().value());
  }
  fs::path old = tmp;
  if (::renameat2(AT_FDCWD, tmp.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) != 0) {
    const int err = errno;
    const bool unsupported = err == EINVAL || err == ENOSYS || err == ENOTSUP;
    if (unsupported) {
      // No atomic exchange here (NFS, some FUSE folders): the old folder goes
      // aside, the new one takes its name; for that moment there is neither.
      old = make_sibling(target, ".old-");
      if (::rename(target.c_str(), old.c_str()) == 0) {
        if (::rename(tmp.c_str(), target.c_str()) == 0) {
          remove_old_outputs(old);
          return;
        }
        const int e2 = errno;
        ::rename(old.c_str(), target.c_str());
        move_entries(tmp, target, theirs);
        fail("cannot rename the new folder into place", e2);
      }
      const int e2 = errno;
      fs::remove(old, ec);
      move_entries(tmp, target, theirs);
      fail("cannot rename the old folder aside", e2);
    }
    move_entries(tmp, target, theirs);
    fail("cannot exchange the new folder with the old one", err);
  }
  remove_old_outputs(old);
}

void check_output_folder(const std::string& dir, std::string_view what) {
  const std::string name = std::string(what) + " " + quote_name(dir);
  if (dir.empty()) throw Error(std::string(what) + ": the folder name is empty");
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw Error(name + " is a file, not a folder");
  const fs::path given = fs::absolute(dir);
  const fs::path canonical = fs::weakly_canonical(given, ec);
  if (is_system_folder(given) || (!ec && is_system_folder(canonical)))
    throw Error(name + " is a system folder (" + canonical.string() +
                "); choose a folder of its own");
  if (is_nonempty_folder(dir) && !is_output_folder(dir))
    throw Error(name +
                " holds files and no footfall bench.json (not a bench output folder); footfall "
                "replaces its output folder as a whole, so choose a new or empty folder");
  // The folder is replaced by a sibling: its parent must take new entries.
  const fs::path base = existing_ancestor(folder_path(dir).parent_path());
  if (!fs::is_directory(base, ec))
    throw Error(name + ": " + quote_name(base.string()) + " is not a folder");
  if (::access(base.c_str(), W_OK | X_OK) != 0)
    throw Error(name + ": " + quote_name(base.string()) + " is not writable");
}

bool is_picture_name(std::string_view name) {
  if (!name.starts_with("plan_") || !name.ends_with(".png") || name.size() > 200) return false;
  if (name.find("..") != std::string_view::npos) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
  });
}

void write_outputs(const std::string& dir, const SuiteInfo& s, const BenchResult& r,
                   const Shard& shard, int threads) {
  check_output_folder(dir, "output folder");
  write_folder_atomic(dir, [&](const std::string& tmp) {
    write_all(tmp, s, r.rows, write_pictures(tmp, r), shard, threads, r.seconds);
  });
}

void write_partial_outputs(const std::string& dir, const SuiteInfo& s, const BenchResult& r,
                           const Shard& shard, int threads) {
  check_output_folder(dir, "output folder");
  write_folder_atomic(dir, [&](const std::string& tmp) {
    const std::vector<std::string> pictures = write_pictures(tmp, r);
    const fs::path d(tmp);
    io::write_file_atomic((d / kPartialRunsFile).string(), runs_csv(r.rows));
    io::write_file_atomic(
        (d / "bench.json").string(),
        info_json(s, shard, threads, r.seconds, r.rows.size(), pictures, false).dump(1) + "\n");
  });
}

ResumeState read_resume_state(const std::string& dir, const SuiteInfo& s, const Shard& shard) {
  ResumeState state;
  std::error_code ec;
  if (!fs::exists(dir, ec) || (fs::is_directory(dir, ec) && fs::is_empty(dir, ec))) return state;
  const std::string what = "--resume: " + quote_name(dir);
  if (!is_output_folder(dir))
    throw Error(what + " is not a footfall bench output folder (no bench.json)");
  const json j = read_bench_json(dir, what);
  bool complete = true;
  long long runs = 0;
  std::vector<std::string> pictures;
  try {
    const std::string suite = j.at("suite").get<std::string>();
    if (suite != s.name)
      throw Error("holds a run of suite " + quote_name(suite) + ", not " + quote_name(s.name));
    if (j.at("suite_text").get<std::string>() != s.text)
      throw Error("holds a run of another text of suite " + quote_name(s.name) +
                  " (the suite file changed since)");
    const long long index = j.at("shard")[0].get<long long>();
    const long long count = j.at("shard")[1].get<long long>();
    if (index != shard.index || count != shard.count)
      throw Error("holds shard " + std::to_string(index) + "/" + std::to_string(count) +
                  ", not shard " + std::to_string(shard.index) + "/" + std::to_string(shard.count));
    const std::size_t total = j.at("total_runs").get<std::size_t>();
    if (total != s.total_runs)
      throw Error("holds a suite of " + std::to_string(total) + " runs, not " +
                  std::to_string(s.total_runs));
    const json inputs = j.value("inputs", json::object());
    for (const auto& [input, hash] : s.inputs)
      if (!inputs.contains(input) || inputs.at(input).get<std::string>() != hash)
        throw Error("holds a run made with another version of the " + input +
                    " (it changed since)");
    for (const auto& item : inputs.items()) {
      const std::string& input = item.key();  // a name, not a binding: lambdas capture it
      if (std::none_of(s.inputs.begin(), s.inputs.end(),
                       [&](const auto& i) { return i.first == input; }))
        throw Error("holds a run that read the " + input + ", which the suite no longer reads");
    }
    complete = j.value("complete", true);
    runs = j.at("runs").get<long long>();
    state.seconds = j.at("seconds").get<double>();
    for (const auto& p : j.at("pictures")) {
      const std::string file = p.get<std::string>();
      if (!is_picture_name(file))
        throw Error("lists the picture name " + quote_name(file) +
                    ", which is not a plain plan_*.png file name");
      pictures.push_back(file);
    }
  } catch (const json::exception& e) {
    throw Error(what + ": bench.json: missing or malformed field (" + e.what() + ")");
  } catch (const Error& e) {
    throw Error(what + " " + e.what());
  }
  if (complete) {
    state.kind = ResumeState::Kind::kComplete;
    return state;
  }
  const std::string csv_path = (fs::path(dir) / kPartialRunsFile).string();
  state.rows = parse_runs_csv(io::read_file(csv_path, "partial runs file"), csv_path);
  if (static_cast<long long>(state.rows.size()) != runs)
    throw Error(what + ": " + std::string(kPartialRunsFile) + " holds " +
                std::to_string(state.rows.size()) + " runs, its bench.json says " +
                std::to_string(runs));
  for (const std::string& file : pictures)
    state.pictures.push_back(
        {file, io::read_file((fs::path(dir) / file).string(), "bench picture")});
  state.kind = ResumeState::Kind::kPartial;
  return state;
}

void merge_outputs(const std::vector<std::string>& dirs, const std::string& out_dir) {
  if (dirs.empty()) throw Error("bench merge: no shard folders given");
  check_output_folder(out_dir, "bench merge: --out");
  std::error_code ec;
  const fs::path out_canonical = fs::weakly_canonical(fs::absolute(out_dir), ec);
  for (const std::string& dir : dirs)
    if (fs::weakly_canonical(fs::absolute(dir), ec) == out_canonical)
      throw Error("bench merge: --out " + quote_name(out_dir) + " is the shard folder " +
                  quote_name(dir) + "; merge into a folder of its own");
  SuiteInfo s;
  std::vector<RunRow> rows;
  std::vector<std::pair<std::string, std::string>> pictures;  // (folder, file)
  std::set<long long> shards;
  long long count = 0;
  int threads = 0;
  double seconds = 0.0;
  std::string first;
  json first_inputs;
  for (const std::string& dir : dirs) {
    const std::string info_path = (fs::path(dir) / "bench.json").string();
    const json j = read_bench_json(dir, "bench merge");
    try {
      if (j.at("format") != "footfall.bench" || j.at("version") != 1)
        throw Error("not a footfall.bench v1 file");
      if (!j.value("complete", true))
        throw Error("is an interrupted run (" + std::to_string(j.at("runs").get<long long>()) +
                    " runs done); finish it with footfall bench --resume first");
      const std::string text = j.at("suite_text").get<std::string>();
      const long long index = j.at("shard")[0].get<long long>();
      const long long n = j.at("shard")[1].get<long long>();
      if (n < 1 || n > 100000 || index < 1 || index > n)
        throw Error("declares shard " + std::to_string(index) + "/" + std::to_string(n) +
                    ", which needs 1 ≤ K ≤ N ≤ 100000");
      const json inputs = j.value("inputs", json::object());
      if (first.empty()) {
        first = dir;
        first_inputs = inputs;
        s.name = j.at("suite").get<std::string>();
        s.path = j.at("suite_file").get<std::string>();
        s.text = text;
        for (const auto& k : j.at("scorers"))
          s.scorers.push_back({k.at("name").get<std::string>(),
                               scorer_kind_from_string(k.at("type").get<std::string>()),
                               k.at("weights").get<std::string>()});
        if (!j.at("compare").is_null())
          s.compare = std::make_pair(j.at("compare")[0].get<std::string>(),
                                     j.at("compare")[1].get<std::string>());
        for (const auto& c : j.at("com_rules"))
          s.com_rules.push_back(com_rule_from_string(c.get<std::string>()));
        s.seeds = j.at("seeds").get<std::vector<std::uint64_t>>();
        s.max_steps = j.at("max_steps").get<int>();
        s.max_time_s = j.at("max_time_s").get<double>();
        s.lookahead_steps = j.value("lookahead_steps", planners::kDefaultLookaheadSteps);
        s.body_path_planner = planners::body_path_planner_from_string(
            j.value("body_path_planner", std::string("rrt_connect")));
        s.total_runs = j.at("total_runs").get<std::size_t>();
        for (const auto& [input, hash] : inputs.items())
          s.inputs.emplace_back(input, hash.get<std::string>());
        count = n;
      } else if (text != s.text || j.at("suite").get<std::string>() != s.name) {
        throw Error("comes from another suite than '" + first + "'");
      } else if (inputs != first_inputs) {
        throw Error("was run with other inputs (weights or terrain files) than '" + first + "'");
      } else if (n != count) {
        throw Error("is shard " + std::to_string(index) + "/" + std::to_string(n) + ", but '" +
                    first + "' is one of " + std::to_string(count));
      }
      if (!shards.insert(index).second)
        throw Error("shard " + std::to_string(index) + "/" + std::to_string(n) + " is given twice");
      threads = std::max(threads, j.at("threads").get<int>());
      seconds += j.at("seconds").get<double>();
      for (const auto& p : j.at("pictures")) {
        const std::string file = p.get<std::string>();
        if (!is_picture_name(file))
          throw Error("lists the picture name " + quote_name(file) +
                      ", which is not a plain plan_*.png file name");
        pictures.emplace_back(dir, file);
      }
    } catch (const json::exception& e) {
      throw Error("bench merge: '" + info_path + "': missing or malformed field (" + e.what() +
                  ")");
    } catch (const Error& e) {
      const std::string m = e.what();
      throw Error(m.rfind("bench merge", 0) == 0 ? m : "bench merge: '" + dir + "' " + m);
    }
    const std::string csv_path = (fs::path(dir) / kRunsFile).string();
    auto part = parse_runs_csv(io::read_file(csv_path, "bench output"), csv_path);
    rows.insert(rows.end(), std::make_move_iterator(part.begin()),
                std::make_move_iterator(part.end()));
  }
  if (static_cast<long long>(shards.size()) != count)
    throw Error("bench merge: " + std::to_string(shards.size()) + " of " + std::to_string(count) +
                " shards given");
  std::sort(rows.begin(), rows.end(),
            [](const RunRow& a, const RunRow& b) { return a.run_id < b.run_id; });
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (rows[i].run_id != i)
      throw Error("bench merge: run " + std::to_string(i) +
                  (i < rows.size() && rows[i].run_id < i ? " appears twice" : " is missing"));
  if (rows.size() != s.total_runs)
    throw Error("bench merge: " + std::to_string(rows.size()) + " runs, the suite has " +
                std::to_string(s.total_runs));
  std::map<std::string, std::string> by_file;  // sorted by name, as write_outputs lists them
  for (const auto& [dir, file] : pictures) by_file[file] = dir;
  // Into a temporary folder first: a picture that cannot be read leaves nothing.
  write_folder_atomic(out_dir, [&](const std::string& tmp) {
    std::vector<std::string> files;
    for (const auto& [file, dir] : by_file) {
      io::write_file_atomic((fs::path(tmp) / file).string(),
                            io::read_file((fs::path(dir) / file).string(), "bench picture"));
      files.push_back(file);
    }
    write_all(tmp, s, rows, files, Shard{1, 1}, threads, seconds);
  });
}

}  // namespace footfall::bench
