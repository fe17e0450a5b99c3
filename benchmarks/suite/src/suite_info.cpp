// SuiteInfo: the suite facts the outputs need. Its fields are listed once, in
// kFields: how each is taken from the suite, written into bench.json and read
// back from it.

#include <array>
#include <cstdio>
#include <string_view>

#include "footfall/error.hpp"
#include "footfall/io/atomic_file.hpp"
#include "output_files.hpp"

namespace footfall::bench {

namespace {

using nlohmann::json;

/// FNV-1a, 64 bits, as 16 hex digits: tells whether an input changed.
std::string content_hash(std::string_view bytes) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ULL;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(hash));
  return buf;
}

/// SuiteInfo::inputs: the suite text, each learned scorer's weights file and
/// each terrain read from a file, with the hash of its bytes.
std::vector<std::pair<std::string, std::string>> inputs_of(const Suite& suite) {
  std::vector<std::pair<std::string, std::string>> inputs;
  inputs.emplace_back("suite text", content_hash(suite.text));
  for (const ScorerSpec& scorer : suite.scorers)
    if (!scorer.weights_path.empty())
      inputs.emplace_back("weights file of scorer '" + scorer.label + "'",
                          content_hash(io::read_file(scorer.weights_path, "weights file",
                                                     io::kMaxSmallInputBytes)));
  for (const TerrainCase& terrain : suite.terrains) {
    if (terrain.file.empty()) continue;
    try {
      inputs.emplace_back("file of terrain '" + terrain.name + "'",
                          content_hash(io::read_file(terrain.file, "terrain file")));
    } catch (const Error& e) {
      throw Error("terrain '" + terrain.name + "': " + e.what());
    }
  }
  return inputs;
}

json scorers_json(const SuiteInfo& info) {
  json scorers = json::array();
  for (const ScorerSpec& scorer : info.scorers)
    scorers.push_back({{"name", scorer.label},
                       {"type", std::string(to_string(scorer.kind))},
                       {"weights", scorer.weights_path}});
  return scorers;
}

void read_scorers(SuiteInfo& info, const json& scorers) {
  for (const auto& scorer : scorers)
    info.scorers.push_back({scorer.at("name").get<std::string>(),
                            scorer_kind_from_string(scorer.at("type").get<std::string>()),
                            scorer.at("weights").get<std::string>()});
}

json com_rules_json(const SuiteInfo& info) {
  json rules = json::array();
  for (ComRule rule : info.com_rules) rules.push_back(std::string(to_string(rule)));
  return rules;
}

void read_com_rules(SuiteInfo& info, const json& rules) {
  for (const auto& rule : rules)
    info.com_rules.push_back(com_rule_from_string(rule.get<std::string>()));
}

json inputs_json(const SuiteInfo& info) {
  json inputs = json::object();
  for (const auto& [what, hash] : info.inputs) inputs[what] = hash;
  return inputs;
}

/// One field of SuiteInfo: its bench.json key, and how it is taken from the
/// suite, written and read (from the whole bench.json, so a field that older
/// files lack can have its default).
struct Field {
  std::string_view key;
  void (*from_suite)(SuiteInfo&, const Suite&);
  json (*write)(const SuiteInfo&);
  void (*read)(SuiteInfo&, const json& bench);
};

// The order is SuiteInfo's: it is the order fields are taken from the suite
// (the inputs, which read files, last) and read from bench.json.
constexpr std::array kFields{
    Field{"suite", [](SuiteInfo& i, const Suite& s) { i.name = s.name; },
          [](const SuiteInfo& i) { return json(i.name); },
          [](SuiteInfo& i, const json& b) { i.name = b.at("suite").get<std::string>(); }},
    Field{"suite_file", [](SuiteInfo& i, const Suite& s) { i.path = s.path; },
          [](const SuiteInfo& i) { return json(i.path); },
          [](SuiteInfo& i, const json& b) { i.path = b.at("suite_file").get<std::string>(); }},
    Field{"suite_text", [](SuiteInfo& i, const Suite& s) { i.text = s.text; },
          [](const SuiteInfo& i) { return json(i.text); },
          [](SuiteInfo& i, const json& b) { i.text = b.at("suite_text").get<std::string>(); }},
    Field{"scorers", [](SuiteInfo& i, const Suite& s) { i.scorers = s.scorers; }, scorers_json,
          [](SuiteInfo& i, const json& b) { read_scorers(i, b.at("scorers")); }},
    Field{"compare", [](SuiteInfo& i, const Suite& s) { i.compare = s.compare; },
          [](const SuiteInfo& i) {
            return i.compare ? json::array({i.compare->first, i.compare->second}) : json();
          },
          [](SuiteInfo& i, const json& b) {
            if (!b.at("compare").is_null())
              i.compare = std::make_pair(b.at("compare")[0].get<std::string>(),
                                         b.at("compare")[1].get<std::string>());
          }},
    Field{"com_rules", [](SuiteInfo& i, const Suite& s) { i.com_rules = s.com_rules; },
          com_rules_json,
          [](SuiteInfo& i, const json& b) { read_com_rules(i, b.at("com_rules")); }},
    Field{"seeds", [](SuiteInfo& i, const Suite& s) { i.seeds = s.seeds; },
          [](const SuiteInfo& i) { return json(i.seeds); },
          [](SuiteInfo& i, const json& b) {
            i.seeds = b.at("seeds").get<std::vector<std::uint64_t>>();
          }},
    Field{"max_steps", [](SuiteInfo& i, const Suite& s) { i.max_steps = s.max_steps; },
          [](const SuiteInfo& i) { return json(i.max_steps); },
          [](SuiteInfo& i, const json& b) { i.max_steps = b.at("max_steps").get<int>(); }},
    Field{"max_time_s", [](SuiteInfo& i, const Suite& s) { i.max_time_s = s.max_time_s; },
          [](const SuiteInfo& i) { return json(i.max_time_s); },
          [](SuiteInfo& i, const json& b) { i.max_time_s = b.at("max_time_s").get<double>(); }},
    Field{"lookahead_steps",
          [](SuiteInfo& i, const Suite& s) { i.lookahead_steps = s.lookahead_steps; },
          [](const SuiteInfo& i) { return json(i.lookahead_steps); },
          [](SuiteInfo& i, const json& b) {
            i.lookahead_steps = b.value("lookahead_steps", planners::kDefaultLookaheadSteps);
          }},
    Field{"body_path_planner",
          [](SuiteInfo& i, const Suite& s) { i.body_path_planner = s.body_path_planner; },
          [](const SuiteInfo& i) {
            return json(std::string(planners::to_string(i.body_path_planner)));
          },
          [](SuiteInfo& i, const json& b) {
            i.body_path_planner = planners::body_path_planner_from_string(
                b.value("body_path_planner", std::string("rrt_connect")));
          }},
    Field{
        "total_runs", [](SuiteInfo& i, const Suite& s) { i.total_runs = s.run_count(); },
        [](const SuiteInfo& i) { return json(i.total_runs); },
        [](SuiteInfo& i, const json& b) { i.total_runs = b.at("total_runs").get<std::size_t>(); }},
    Field{"inputs", [](SuiteInfo& i, const Suite& s) { i.inputs = inputs_of(s); }, inputs_json,
          [](SuiteInfo& i, const json& b) {
            const json inputs = b.value("inputs", json::object());
            for (const auto& [input, hash] : inputs.items())
              i.inputs.emplace_back(input, hash.get<std::string>());
          }},
};

}  // namespace

SuiteInfo SuiteInfo::of(const Suite& suite) {
  SuiteInfo info;
  for (const Field& field : kFields) field.from_suite(info, suite);
  return info;
}

json suite_info_json(const SuiteInfo& suite) {
  json out = json::object();
  for (const Field& field : kFields) out[std::string(field.key)] = field.write(suite);
  return out;
}

SuiteInfo suite_info_from_json(const json& bench) {
  SuiteInfo info;
  for (const Field& field : kFields) field.read(info, bench);
  return info;
}

}  // namespace footfall::bench
