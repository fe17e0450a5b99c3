#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "commands.hpp"
#include "footfall/error.hpp"
#include "footfall/io/atomic_file.hpp"
#include "footfall/learning/walker.hpp"
#include "footfall/learning/weights_io.hpp"
#include "footfall/name_table.hpp"
#include "model_options.hpp"

namespace footfall::cli {

namespace {

Args walk_args() {
  std::vector<OptionSpec> specs{
      {"weights", "FILE",
       "learned weights (from footfall train --out); needed for --scorer learned", ""},
      {"scorer", "NAME",
       join_names(scorer_kind_names()) + " (zero: the reward only; hand: hand-tuned)",
       std::string(to_string(ScorerKind::kLearned)),
       one_of([](const std::string& n) { (void)scorer_kind_from_string(n); })},
      {"steps", "N", "step budget of the walk", "1000", whole(0, 100'000'000)},
      {"seed", "S", "tie-break seed", "1", seed_values()},
      {"json", "FILE", "write steps, falls, min_margin, mean_margin here (JSON)", ""},
  };
  for (auto& s : model_option_specs("")) specs.push_back(s);
  return Args(
      "footfall walk --weights FILE [options]",
      "Walks greedily on flat ground or a terrain with a learned value or a baseline scorer.",
      std::move(specs));
}

void write_walk_json(const std::string& path, const WalkResult& w, std::string_view scorer,
                     ComRule rule) {
  const nlohmann::json j = {{"format", "footfall.walk"},
                            {"version", 1},
                            {"scorer", std::string(scorer)},
                            {"com_rule", std::string(to_string(rule))},
                            {"steps", w.steps},
                            {"falls", w.end == WalkEnd::kFall ? 1 : 0},
                            {"end", std::string(to_string(w.end))},
                            {"min_margin", w.min_margin_m},
                            {"mean_margin", w.mean_margin_m},
                            {"progress", w.progress_m},
                            {"com_fallbacks", w.com_fallbacks}};
  io::write_file_atomic(path, j.dump(2) + "\n");
}

}  // namespace

int walk_command(std::span<char* const> argv) {
  Args a = walk_args();
  a.parse(argv);
  if (a.help_requested()) {
    std::cout << a.help();
    return 0;
  }
  const ScorerKind kind = scorer_kind_from_string(a.str("scorer"));
  const std::string scorer_name(to_string(kind));
  std::shared_ptr<const WeightsFile> weights;
  if (a.given("weights"))
    weights = std::make_shared<const WeightsFile>(load_weights(a.str("weights")));
  if (kind == ScorerKind::kLearned && !weights)
    throw Error("footfall walk --scorer " + scorer_name + " needs --weights FILE");
  const ComRule rule = a.given("com") ? com_rule_from_string(a.str("com"))
                       : weights      ? weights->com_rule
                                      : ComRule::kIncentre;
  const StepModel model =
      make_model(a, rule, weights ? &weights->robot : nullptr, weights ? &weights->grid : nullptr);
  const std::shared_ptr<const Scorer> scorer = make_scorer(kind, weights, model.config().robot);
  const WalkResult w =
      walk(model, *scorer,
           WalkOptions{.max_steps = static_cast<int>(a.integer("steps")), .seed = a.seed("seed")});
  std::printf(
      "%s scorer, %s rule: %d steps, ended by %s, %.3f m forward, min margin %.4f m, mean "
      "%.4f m\n",
      scorer_name.c_str(), std::string(to_string(rule)).c_str(), w.steps,
      std::string(to_string(w.end)).c_str(), w.progress_m, w.min_margin_m, w.mean_margin_m);
  if (a.given("json")) write_walk_json(a.str("json"), w, scorer_name, rule);
  return 0;
}

}  // namespace footfall::cli
