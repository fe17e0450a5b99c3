#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "commands.hpp"
#include "footfall/error.hpp"
#include "footfall/experiments/navigation_training.hpp"
#include "footfall/experiments/terrain_walks.hpp"
#include "footfall/io/atomic_file.hpp"
#include "footfall/learning/feature_scaling.hpp"
#include "footfall/learning/features.hpp"
#include "footfall/learning/report_experiment.hpp"
#include "footfall/learning/td0.hpp"
#include "footfall/learning/weights_io.hpp"
#include "footfall/name_table.hpp"
#include "interrupt.hpp"
#include "model_options.hpp"
#include "progress.hpp"
#include "report_table.hpp"
#include "run_inputs.hpp"
#include "terrain_walks_table.hpp"

namespace footfall::cli {

namespace {

/// The names --preset takes (one per way the command runs).
constexpr std::array<std::string_view, 7> kPresets{"footfall",  "report-literal", "seed-report",
                                                   "com-rules", "terrain",        "terrain-kinds",
                                                   "navigation"};

void check_preset(const std::string& name) {
  if (std::find(kPresets.begin(), kPresets.end(), name) == kPresets.end())
    throw Error("unknown preset '" + name + "' (expected " + join_names(kPresets) + ")");
}

/// The options a resumed run takes from its checkpoint instead.
const std::vector<std::string> kRunOptions{
    "trajectories", "transitions", "step-cap", "seed",    "features", "scaling", "update",
    "target",       "alpha",       "gamma",    "epsilon", "com",      "robot",   "grid"};

/// The options each experiment preset runs without: giving one is an error.
struct PresetRefusals {
  std::string_view preset;
  std::vector<std::string_view> options;
};

const std::vector<PresetRefusals>& preset_refusals() {
  static const std::vector<std::string_view> report{
      "out",        "features",         "scaling", "update", "target",      "alpha",
      "gamma",      "epsilon",          "com",     "seed",   "transitions", "robot",
      "grid",       "terrain",          "start",   "goal",   "cell",        "max-surface-z",
      "checkpoint", "checkpoint-every", "resume"};
  static const std::vector<PresetRefusals> table{
      {"seed-report", report},
      {"com-rules", report},
      {"navigation",
       {"features", "scaling", "update", "target", "epsilon", "com", "transitions", "robot", "grid",
        "terrain", "start", "goal", "cell", "max-surface-z", "json", "checkpoint",
        "checkpoint-every", "resume"}},
      {"terrain-kinds",
       {"out", "com", "seed", "transitions", "robot", "grid", "terrain", "start", "goal", "cell",
        "max-surface-z", "checkpoint", "checkpoint-every", "resume"}},
  };
  return table;
}

/// The options only --preset navigation takes.
constexpr std::array<std::string_view, 3> kNavigationOnly{"progress-reward", "step-cost",
                                                          "fall-reward"};

/// @throws Error naming the first option given that the preset does not take.
void check_preset_options(const Args& a) {
  const std::string preset = a.str("preset");
  const bool report = preset == "seed-report" || preset == "com-rules";
  if (!report && preset != "navigation")
    for (const std::string_view o : kNavigationOnly)
      if (a.given(std::string(o)))
        throw Error("option '--" + std::string(o) + "' applies to --preset navigation only");
  for (const PresetRefusals& r : preset_refusals())
    if (r.preset == preset)
      for (const std::string_view o : r.options)
        if (a.given(std::string(o)))
          throw Error("option '--" + std::string(o) + "' does not apply to --preset " + preset);
}

Args train_args() {
  std::vector<OptionSpec> specs{
      {"preset", "NAME",
       "footfall (the defaults below), report-literal (the report's setting: literal update, "
       "fixed rule, raw features, gamma 1, argmax V(s')), seed-report (run the report's "
       "experiment side by side with footfall's and print the table), com-rules (the "
       "learned scorer under each COM rule, same seeds), terrain (terrain39 features, alpha "
       "0.005: for --terrain), terrain-kinds (train and walk on every generated terrain kind "
       "and difficulty, and print the table) or navigation (a curriculum over every generated "
       "kind with random start-goal pairs, for footfall plan; --trajectories per terrain, "
       "default 40)",
       "footfall", one_of(check_preset)},
      {"trajectories", "N", "training episodes", "100", whole(0, 100'000'000)},
      {"transitions", "N", "stop after N transitions in all (0: no limit)", "0",
       whole(0, 1'000'000'000'000LL)},
      {"step-cap", "N", "longest episode and evaluation walk, in steps", "1000",
       whole(1, 100'000'000)},
      {"seed", "S", "random seed (exploration and tie-breaks)", "1", seed_values()},
      {"features", "NAME", "feature set: " + join_names(feature_set_names()), "seed35",
       one_of([](const std::string& n) { (void)feature_set_from_string(n); })},
      {"scaling", "MODE", "feature scaling: " + join_names(scaling_names()), "scaled",
       one_of([](const std::string& n) { (void)scaling_from_string(n); })},
      {"update", "RULE", "TD(0) update: " + join_names(update_rule_names()), "correct",
       one_of([](const std::string& n) { (void)update_rule_from_string(n); })},
      {"target", "MODE", "greedy target: afterstate (r + gamma V(s')) or value-only (V(s'))",
       "afterstate", one_of([](const std::string& n) { (void)policy_target_from_string(n); })},
      {"alpha", "A", "learning rate", "0.05", number(1e-12, 10.0)},
      {"gamma", "G", "discount", "0.95", number(0.0, 1.0)},
      {"epsilon", "E", "exploration probability while training", "0.1", number(0.0, 1.0)},
      {"out", "FILE", "write the learned weights here (JSON)", ""},
      {"json", "FILE",
       "write the results here (JSON): the table of an experiment preset, else the training "
       "summary",
       ""},
      {"seeds", "N", "seed-report, com-rules, terrain-kinds: seeds per strategy or case", "5",
       whole(1, 1000)},
      {"threads", "N", "seed-report, com-rules, terrain-kinds: worker threads", "2", whole(1, 256)},
      {"difficulties", "LIST", "terrain-kinds: difficulties, comma-separated", "0.3,0.6,1"},
      {"quiet", "", "no progress output", ""},
      {"progress-reward", "R", "navigation: reward per metre of progress along the path", "1",
       number(0.0, 1e3)},
      {"fall-reward", "R", "navigation: reward of a fall or a stuck end", "-5", number(-1e6, 0.0)},
      {"step-cost", "C", "navigation: cost of every stable step (> 0 also makes the goal terminal)",
       "0", number(0.0, 1e3)},
      {"checkpoint", "FILE",
       "save the run here every --checkpoint-every trajectories and on SIGINT/SIGTERM (plain "
       "training, with or without --terrain; not the experiment presets or navigation)",
       ""},
      {"checkpoint-every", "N", "trajectories between checkpoints", "10", whole(1, 1'000'000)},
      {"resume", "FILE",
       "continue the run saved in this checkpoint (to the same final weights); give the same "
       "--terrain (checked by content), --start, --goal and sampling options; not for the "
       "experiment presets or navigation",
       ""},
  };
  for (auto& s : model_option_specs("incentre")) specs.push_back(s);
  Args a("footfall train [options]",
         "Learns a linear value with TD(0) on flat ground or a terrain, then walks greedily with "
         "it.",
         std::move(specs));
  a.excludes("resume", kRunOptions,
             "does not apply to --resume: the checkpoint holds the run's options");
  return a;
}

void apply_preset(const std::string& preset, TrainOptions& t, std::string& com) {
  if (preset == "footfall") return;
  if (preset == "terrain" || preset == "terrain-kinds") {
    t = experiments::terrain_training();
    return;
  }
  if (preset == "report-literal") {
    t.update = UpdateRule::kSeedLiteral;
    t.scaling = Scaling::kRaw;
    t.gamma = 1.0;
    t.target = PolicyTarget::kValueOnly;
    com = "fixed";
    return;
  }
  check_preset(preset);  // the experiment presets do not train here
}

TrainOptions train_options(const Args& a, std::string& com) {
  TrainOptions t;
  com = a.str("com");
  apply_preset(a.str("preset"), t, com);
  t.trajectories = static_cast<int>(a.integer("trajectories"));
  t.max_transitions = a.integer("transitions");
  t.step_cap = static_cast<int>(a.integer("step-cap"));
  t.seed = a.seed("seed");
  if (a.given("features")) t.features = feature_set_from_string(a.str("features"));
  if (a.given("scaling")) t.scaling = scaling_from_string(a.str("scaling"));
  if (a.given("update")) t.update = update_rule_from_string(a.str("update"));
  if (a.given("target")) t.target = policy_target_from_string(a.str("target"));
  if (a.given("alpha")) t.alpha = a.number("alpha");
  if (a.given("gamma")) t.gamma = a.number("gamma");
  if (a.given("epsilon")) t.epsilon = a.number("epsilon");
  if (a.given("com")) com = a.str("com");
  return t;
}

int run_experiment(const Args& a, const std::string& preset) {
  ReportOptions o;
  o.seeds = static_cast<int>(a.integer("seeds"));
  o.trajectories = static_cast<int>(a.integer("trajectories"));
  o.step_cap = static_cast<int>(a.integer("step-cap"));
  o.threads = static_cast<int>(a.integer("threads"));
  const bool report = preset == "seed-report";
  const auto strategies = report ? report_strategies() : com_rule_strategies();
  Progress bar(preset, static_cast<int>(strategies.size()) * o.seeds, a.flag("quiet"));
  const auto t0 = std::chrono::steady_clock::now();
  const auto rows = run_report_experiment(strategies, o, [&](int done, int) { bar.update(done); });
  bar.finish();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  print_report_table(std::cout, rows, o, report ? kReportTitle : "COM rules");
  std::printf("(%zu runs in %.1f s on %d threads)\n",
              rows.size() * static_cast<std::size_t>(o.seeds), seconds, o.threads);
  if (a.given("json")) write_report_json(a.str("json"), rows, o);
  return 0;
}

int run_navigation(const Args& a) {
  experiments::NavigationOptions o;
  if (a.given("trajectories"))
    o.trajectories_per_terrain = static_cast<int>(a.integer("trajectories", 1, 1'000'000));
  if (a.given("step-cap")) o.step_cap = static_cast<int>(a.integer("step-cap", 1, 1'000'000));
  o.progress_per_m = a.number("progress-reward");
  o.step_cost = a.number("step-cost");
  if (a.given("gamma")) o.gamma = a.number("gamma");
  o.fall_reward = a.number("fall-reward");
  if (a.given("alpha")) o.alpha = a.number("alpha", 1e-9, 10.0);
  o.seed = a.seed("seed");
  const auto t0 = std::chrono::steady_clock::now();
  Progress bar("navigation training",
               static_cast<int>(std::size(experiments::kNavigationStages) *
                                terrain::curriculum_kind_names().size()),
               a.flag("quiet"));
  const WeightsFile w = experiments::train_navigation(o, [&](int done, int) { bar.update(done); });
  bar.finish();
  std::printf("navigation training: %lld transitions in %.1f s%s\n",
              static_cast<long long>(w.transitions),
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
              w.diverged ? "; weights diverged" : "");
  if (a.given("out")) {
    save_weights(a.str("out"), w);
    std::printf("weights written to %s\n", a.str("out").c_str());
  }
  return 0;
}

int run_terrain_kinds(const Args& a) {
  experiments::TerrainWalkOptions o;
  o.difficulties = number_list(a, "difficulties", 0);
  for (double d : o.difficulties)
    if (!(d >= 0.0 && d <= 1.0))
      throw Error("option '--difficulties': " + std::to_string(d) + " is outside [0, 1]");
  o.seeds = a.given("seeds") ? static_cast<int>(a.integer("seeds")) : 3;
  std::string ignored;
  o.train = train_options(a, ignored);  // the terrain preset, then the options given
  if (a.given("step-cap")) o.step_cap = static_cast<int>(a.integer("step-cap", 1, 1'000'000));
  o.threads = static_cast<int>(a.integer("threads"));
  Progress bar(
      "terrain kinds",
      static_cast<int>(terrain::curriculum_kind_names().size() * o.difficulties.size()) * o.seeds,
      a.flag("quiet"));
  const auto t0 = std::chrono::steady_clock::now();
  const auto cases = experiments::run_terrain_walks(o, [&](int done, int) { bar.update(done); });
  bar.finish();
  print_terrain_walks_table(
      cases, o, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  if (a.given("json")) write_terrain_walks_json(a.str("json"), cases, o);
  return 0;
}

}  // namespace

/// Every output location is checked before training starts, so a bad one
/// fails in a second rather than after the work.
void check_outputs(const Args& a) {
  for (const char* o : {"out", "json", "checkpoint"})
    if (a.given(o)) io::check_output_file(a.str(o), std::string("option '--") + o + "'");
}

/// The summary `--json` writes for plain training: what the run printed.
void write_training_json(const std::string& path, const std::string& com, const TrainResult& r,
                         double seconds, const WalkResult& w) {
  const nlohmann::json j = {{"format", "footfall.train"},
                            {"version", 1},
                            {"com_rule", com},
                            {"trajectories", r.episode_steps.size()},
                            {"transitions", r.transitions},
                            {"diverged", r.diverged},
                            {"seconds", seconds},
                            {"greedy_walk",
                             {{"steps", w.steps},
                              {"end", std::string(to_string(w.end))},
                              {"progress_m", w.progress_m},
                              {"min_margin_m", w.min_margin_m},
                              {"mean_margin_m", w.mean_margin_m}}}};
  io::write_file_atomic(path, j.dump(2) + "\n");
}

int train_command(std::span<char* const> argv) {
  Args a = train_args();
  a.parse(argv);
  if (a.help_requested()) {
    std::cout << a.help();
    return 0;
  }
  check_outputs(a);
  check_preset_options(a);
  if (a.str("preset") == "seed-report" || a.str("preset") == "com-rules")
    return run_experiment(a, a.str("preset"));
  if (a.str("preset") == "navigation") return run_navigation(a);
  if (a.str("preset") == "terrain-kinds") return run_terrain_kinds(a);
  std::string com;
  TrainOptions t;
  std::optional<Checkpoint> resumed;
  if (a.given("resume")) {
    // The run's options, robot, grid and rule come from the checkpoint (the
    // parser refuses kRunOptions with --resume; --preset is refused here, after
    // the experiment presets have said that --resume does not apply to them).
    if (a.given("preset"))
      throw Error(
          "option '--preset' does not apply to --resume: the checkpoint holds the run's "
          "options");
    resumed = load_checkpoint(a.str("resume"));
    t = resumed->weights.training;
    com = std::string(to_string(resumed->weights.com_rule));
  } else {
    t = train_options(a, com);
  }
  const StepModel model = resumed ? make_model(a, resumed->weights.com_rule,
                                               &resumed->weights.robot, &resumed->weights.grid)
                                  : make_model(a, com_rule_from_string(com));
  const std::string checkpoint =
      a.given("checkpoint") ? a.str("checkpoint") : (resumed ? a.str("resume") : "");
  // What the run is given besides its options, which a resume must give
  // again; only a checkpointed run reads the terrain a second time, for its hash.
  const RunInputs run = checkpoint.empty()
                            ? RunInputs{}
                            : run_inputs(a, model, resumed ? resumed->run.preset : a.str("preset"));
  if (resumed) check_resume_inputs(a.str("resume"), resumed->run, run);
  TrainState state = initial_train_state(model, t);
  if (resumed) {
    state.value = resumed->weights.value;
    state.rng = Rng::from_state(resumed->rng_state);
    state.episodes_done = resumed->episodes_done;
    state.episode_steps = resumed->episode_steps;
    state.transitions = resumed->weights.transitions;
    state.diverged = resumed->weights.diverged;
  }
  const int every = static_cast<int>(a.integer("checkpoint-every"));
  const auto save = [&](const TrainState& st) {
    save_checkpoint(checkpoint,
                    Checkpoint{WeightsFile{st.value, model.config().robot, model.config().grid,
                                           model.config().com_rule, t, st.transitions, st.diverged,
                                           model.config().reward},
                               st.episodes_done, st.episode_steps, st.rng.state(), run});
  };
  const InterruptGuard interrupts;
  Progress bar("training", t.trajectories, a.flag("quiet"));
  const auto t0 = std::chrono::steady_clock::now();
  train_td0_from(model, t, state, [&](const TrainProgress& p, const TrainState& st) {
    bar.update(p.trajectory);
    const bool stop = interrupted();
    if (!checkpoint.empty() && (stop || p.trajectory % every == 0)) save(st);
    return !stop;
  });
  bar.finish();
  if (interrupted()) {
    if (checkpoint.empty()) {
      std::fprintf(stderr, "footfall: interrupted after %d trajectories; no --checkpoint given\n",
                   state.episodes_done);
    } else {
      std::fprintf(stderr, "footfall: interrupted after %d trajectories; resume with %s\n",
                   state.episodes_done, resume_command(checkpoint, run).c_str());
    }
    return 130;
  }
  if (!checkpoint.empty()) save(state);
  const TrainResult r{state.value, state.episode_steps, state.transitions, state.diverged};
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const WalkResult w = walk(model, LearnedScorer(r.value, t.gamma, t.target),
                            WalkOptions{.max_steps = t.step_cap, .seed = t.seed});
  std::printf("trained %zu trajectories (%lld transitions) in %.2f s%s\n", r.episode_steps.size(),
              static_cast<long long>(r.transitions), seconds,
              r.diverged ? "; weights diverged, training stopped" : "");
  std::printf(
      "greedy walk (%s rule): %d steps, ended by %s, %.3f m forward, min margin %.4f m, mean %.4f "
      "m\n",
      com.c_str(), w.steps, std::string(to_string(w.end)).c_str(), w.progress_m, w.min_margin_m,
      w.mean_margin_m);
  const WeightsFile file{
      r.value, model.config().robot, model.config().grid, model.config().com_rule,
      t,       r.transitions,        r.diverged,          model.config().reward};
  if (a.given("out")) {
    save_weights(a.str("out"), file);
    std::printf("weights written to %s\n", a.str("out").c_str());
  }
  if (a.given("json")) {
    write_training_json(a.str("json"), com, r, seconds, w);
    std::printf("summary written to %s\n", a.str("json").c_str());
  }
  return 0;
}

}  // namespace footfall::cli
