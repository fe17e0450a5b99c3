#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "commands.hpp"
#include "footfall/error.hpp"
#include "footfall/io/atomic_file.hpp"
#include "footfall/learning/feature_scaling.hpp"
#include "footfall/learning/features.hpp"
#include "footfall/learning/report_experiment.hpp"
#include "footfall/learning/td0.hpp"
#include "footfall/learning/weights_io.hpp"
#include "footfall/name_table.hpp"
#include "interrupt.hpp"
#include "model_options.hpp"
#include "navigation.hpp"
#include "progress.hpp"
#include "report_table.hpp"
#include "run_inputs.hpp"
#include "terrain_walks.hpp"

namespace footfall::cli {

namespace {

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
       "footfall"},
      {"trajectories", "N", "training episodes", "100"},
      {"transitions", "N", "stop after N transitions in all (0: no limit)", "0"},
      {"step-cap", "N", "longest episode and evaluation walk, in steps", "1000"},
      {"seed", "S", "random seed (exploration and tie-breaks)", "1"},
      {"features", "NAME", "feature set: " + join_names(feature_set_names()), "seed35"},
      {"scaling", "MODE", "feature scaling: " + join_names(scaling_names()), "scaled"},
      {"update", "RULE", "TD(0) update: " + join_names(update_rule_names()), "correct"},
      {"target", "MODE", "greedy target: afterstate (r + gamma V(s')) or value-only (V(s'))",
       "afterstate"},
      {"alpha", "A", "learning rate", "0.05"},
      {"gamma", "G", "discount", "0.95"},
      {"epsilon", "E", "exploration probability while training", "0.1"},
      {"out", "FILE", "write the learned weights here (JSON)", ""},
      {"json", "FILE",
       "write the results here (JSON): the table of an experiment preset, else the training "
       "summary",
       ""},
      {"seeds", "N", "seed-report, com-rules, terrain-kinds: seeds per strategy or case", "5"},
      {"threads", "N", "seed-report, com-rules, terrain-kinds: worker threads", "2"},
      {"difficulties", "LIST", "terrain-kinds: difficulties, comma-separated", "0.3,0.6,1"},
      {"quiet", "", "no progress output", ""},
      {"progress-reward", "R", "navigation: reward per metre of progress along the path", "1"},
      {"fall-reward", "R", "navigation: reward of a fall or a stuck end", "-5"},
      {"step-cost", "C", "navigation: cost of every stable step (> 0 also makes the goal terminal)",
       "0"},
      {"checkpoint", "FILE",
       "save the run here every --checkpoint-every trajectories and on SIGINT/SIGTERM (plain "
       "training, with or without --terrain; not the experiment presets or navigation)",
       ""},
      {"checkpoint-every", "N", "trajectories between checkpoints", "10"},
      {"resume", "FILE",
       "continue the run saved in this checkpoint (to the same final weights); give the same "
       "--terrain (checked by content), --start, --goal and sampling options; not for the "
       "experiment presets or navigation",
       ""},
  };
  for (auto& s : model_option_specs("incentre")) specs.push_back(s);
  return Args(
      "footfall train [options]",
      "Learns a linear value with TD(0) on flat ground or a terrain, then walks greedily with it.",
      std::move(specs));
}

void apply_preset(const std::string& preset, TrainOptions& t, std::string& com) {
  if (preset == "footfall") return;
  if (preset == "terrain" || preset == "terrain-kinds") {
    t = terrain_training();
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
  throw Error("unknown preset '" + preset +
              "' (expected footfall, report-literal, seed-report, com-rules, terrain, "
              "terrain-kinds or navigation)");
}

TrainOptions train_options(const Args& a, std::string& com) {
  TrainOptions t;
  com = a.str("com");
  apply_preset(a.str("preset"), t, com);
  t.trajectories = static_cast<int>(a.integer("trajectories", 0, 100'000'000));
  t.max_transitions = a.integer("transitions", 0, 1'000'000'000'000LL);
  t.step_cap = static_cast<int>(a.integer("step-cap", 1, 100'000'000));
  t.seed = a.seed("seed");
  if (a.given("features")) t.features = feature_set_from_string(a.str("features"));
  if (a.given("scaling")) t.scaling = scaling_from_string(a.str("scaling"));
  if (a.given("update")) t.update = update_rule_from_string(a.str("update"));
  if (a.given("target")) t.target = policy_target_from_string(a.str("target"));
  if (a.given("alpha")) t.alpha = a.number("alpha", 1e-12, 10.0);
  if (a.given("gamma")) t.gamma = a.number("gamma", 0.0, 1.0);
  if (a.given("epsilon")) t.epsilon = a.number("epsilon", 0.0, 1.0);
  if (a.given("com")) com = a.str("com");
  return t;
}

int run_experiment(const Args& a, const std::string& preset) {
  for (const char* single :
       {"out",        "features",         "scaling", "update", "target",      "alpha",
        "gamma",      "epsilon",          "com",     "seed",   "transitions", "robot",
        "grid",       "terrain",          "start",   "goal",   "cell",        "max-surface-z",
        "checkpoint", "checkpoint-every", "resume"})
    if (a.given(single))
      throw Error(std::string("option '--") + single + "' does not apply to --preset " + preset);
  ReportOptions o;
  o.seeds = static_cast<int>(a.integer("seeds", 1, 1000));
  o.trajectories = static_cast<int>(a.integer("trajectories", 0, 100'000'000));
  o.step_cap = static_cast<int>(a.integer("step-cap", 1, 100'000'000));
  o.threads = static_cast<int>(a.integer("threads", 1, 256));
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
  if (a.str("preset") == "seed-report" || a.str("preset") == "com-rules")
    return run_experiment(a, a.str("preset"));
  if (a.str("preset") != "navigation")
    for (const char* o : {"progress-reward", "step-cost", "fall-reward"})
      if (a.given(o))
        throw Error(std::string("option '--") + o + "' applies to --preset navigation only");
  if (a.str("preset") == "navigation") {
    for (const char* single : {"features", "scaling", "update", "target", "epsilon", "com",
                               "transitions", "robot", "grid", "terrain", "start", "goal", "cell",
                               "max-surface-z", "json", "checkpoint", "checkpoint-every", "resume"})
      if (a.given(single))
        throw Error(std::string("option '--") + single + "' does not apply to --preset navigation");
    NavigationOptions o;
    if (a.given("trajectories"))
      o.trajectories_per_terrain = static_cast<int>(a.integer("trajectories", 1, 1'000'000));
    if (a.given("step-cap")) o.step_cap = static_cast<int>(a.integer("step-cap", 1, 1'000'000));
    o.progress_per_m = a.number("progress-reward", 0.0, 1e3);
    o.step_cost = a.number("step-cost", 0.0, 1e3);
    if (a.given("gamma")) o.gamma = a.number("gamma", 0.0, 1.0);
    o.fall_reward = a.number("fall-reward", -1e6, 0.0);
    if (a.given("alpha")) o.alpha = a.number("alpha", 1e-9, 10.0);
    o.seed = a.seed("seed");
    const auto t0 = std::chrono::steady_clock::now();
    const WeightsFile w = train_navigation(o, a.flag("quiet"));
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
  if (a.str("preset") == "terrain-kinds") {
    for (const char* single :
         {"out", "com", "seed", "transitions", "robot", "grid", "terrain", "start", "goal", "cell",
          "max-surface-z", "checkpoint", "checkpoint-every", "resume"})
      if (a.given(single))
        throw Error(std::string("option '--") + single +
                    "' does not apply to --preset terrain-kinds");
    TerrainWalkOptions o;
    o.difficulties = number_list(a, "difficulties", 0);
    for (double d : o.difficulties)
      if (!(d >= 0.0 && d <= 1.0))
        throw Error("option '--difficulties': " + std::to_string(d) + " is outside [0, 1]");
    o.seeds = static_cast<int>(a.integer("seeds", 1, 1000));
    if (!a.given("seeds")) o.seeds = 3;
    std::string ignored;
    o.train = train_options(a, ignored);  // the terrain preset, then the options given
    if (a.given("step-cap")) o.step_cap = static_cast<int>(a.integer("step-cap", 1, 1'000'000));
    o.threads = static_cast<int>(a.integer("threads", 1, 256));
    return run_terrain_walks(o, a.flag("quiet"), a.given("json") ? a.str("json") : "");
  }
  std::string com;
  TrainOptions t;
  std::optional<Checkpoint> resumed;
  if (a.given("resume")) {
    // The run's options, robot, grid and rule come from the checkpoint.
    for (const char* o :
         {"preset", "trajectories", "transitions", "step-cap", "seed", "features", "scaling",
          "update", "target", "alpha", "gamma", "epsilon", "com", "robot", "grid"})
      if (a.given(o))
        throw Error(std::string("option '--") + o +
                    "' does not apply to --resume: the checkpoint holds the run's options");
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
  const int every = static_cast<int>(a.integer("checkpoint-every", 1, 1'000'000));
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
