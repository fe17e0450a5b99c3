// footfall plan: footsteps from a start pose to a goal on a terrain.

#include <algorithm>
#include <array>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "data_files.hpp"
#include "footfall/error.hpp"
#include "footfall/io/atomic_file.hpp"
#include "footfall/learning/weights_io.hpp"
#include "footfall/name_table.hpp"
#include "footfall/planners/footstep_planner.hpp"
#include "footfall/planners/plan_drawing.hpp"
#include "footfall/planners/plan_io.hpp"
#include "footfall/terrain/terrain.hpp"
#include "footfall/viewer/plan_page.hpp"
#include "model_options.hpp"
#include "scorer_comparison.hpp"

namespace footfall::cli {

namespace {

/// The names --preset takes.
constexpr std::array<std::string_view, 1> kPresets{"scorers"};

void check_preset(const std::string& name) {
  if (std::find(kPresets.begin(), kPresets.end(), name) == kPresets.end())
    throw Error("unknown preset '" + name + "' (expected " + join_names(kPresets) + ")");
}

/// A default time as the help shows it: "0.4", not "0.400000".
std::string seconds_text(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", s);
  return text;
}

Args plan_args() {
  std::vector<OptionSpec> specs{
      {"preset", "NAME",
       "scorers: instead of one plan, plan 10 random start-goal pairs on every generated kind "
       "at difficulties 0.3, 0.6, 1 with each scorer and print the table",
       "", one_of(check_preset)},
      {"pairs", "N", "--preset scorers: start-goal pairs per terrain", "10", whole(1, 10000)},
      {"threads", "N", "--preset scorers: worker threads", "2", whole(1, 256)},
      {"json", "FILE", "--preset scorers: write every run here (JSON)", ""},
      {"quiet", "", "no progress output", ""},
      {"terrain", "FILE", "the terrain (.bt, .ot, or an IHMC height map .json)", ""},
      {"start", "X,Y,YAW", "start pose [m, m, rad]", ""},
      {"goal", "X,Y", "goal position [m]", ""},
      {"tolerance", "M", "goal tolerance: the COM within this of the goal [m]", "0.15",
       number(1e-3, 100.0)},
      {"scorer", "NAME", join_names(scorer_kind_names()) + " (learned needs --weights)",
       std::string(to_string(ScorerKind::kHand)),
       one_of([](const std::string& n) { (void)scorer_kind_from_string(n); })},
      {"weights", "FILE",
       "learned weights (default: data/weights/navigation.json, from footfall train --preset "
       "navigation)",
       ""},
      robot_option("small"),
      com_option("incentre"),
      grid_option("nav144", " (nav144 turns)"),
      {"steps", "N", "step budget", "2000", whole(1, 10'000'000)},
      {"time", "S", "time budget [s]", "10", number(1e-3, 1e6)},
      {"body-planner", "NAME",
       "OMPL planner of the body path: rrt_connect or rrt_star (the same path for the same "
       "--seed), bit_star or prm_star (not reproducible: they draw from OMPL's own random "
       "numbers, so their paths differ from run to run whatever --seed is; docs/planning.md)",
       "rrt_connect",
       one_of([](const std::string& n) { (void)planners::body_path_planner_from_string(n); })},
      {"lookahead", "N",
       "dead-end check: the chosen step must leave N more stable steps (0 = the scorer alone)", "2",
       whole(0, planners::kMaxLookaheadSteps)},
      {"search", "NAME",
       "how footsteps are chosen: " + join_names(planners::footstep_search_names()) +
           " (greedy: the report's, the scorer alone; lookahead: with the dead-end check; "
           "astar: anytime weighted A* in receding windows)",
       std::string(planners::to_string(planners::kDefaultFootstepSearch)),
       one_of([](const std::string& n) { (void)planners::footstep_search_from_string(n); })},
      {"seed", "S", "seed of the body path and tie-breaks", "1", seed_values()},
      {"out", "FILE", "write the plan here, in --format", ""},
      {"format", "NAME",
       "the file --out writes: footfall (footfall.plan JSON with the request, COM track and "
       "margins), ihmc (IHMC's QuadrupedTimedStepListMessage JSON) or csv (one row per "
       "footstep); docs/planning.md",
       std::string(planners::to_string(planners::PlanFormat::kFootfall)),
       one_of([](const std::string& n) { (void)planners::plan_format_from_string(n); })},
      {"shift-time", "S", "--format ihmc: the COM shift before each swing [s]",
       seconds_text(planners::StepTiming{}.shift_s), number(1e-3, 1e3)},
      {"swing-time", "S", "--format ihmc: each foot's swing [s]",
       seconds_text(planners::StepTiming{}.swing_s), number(1e-3, 1e3)},
      {"png", "FILE",
       "draw the plan over the terrain here (PNG): axes in metres, scale bar, height colour "
       "bar, invalid cells by reason, body path, footsteps by leg, start, goal, legend, and a "
       "title with the status and cause",
       ""},
      {"svg", "FILE", "the same picture as SVG (vector; may be given with --png)", ""},
      {"html", "FILE",
       "a 3-D view of the plan here: one self-contained page (terrain mesh, footsteps by leg, "
       "support triangles, COM track, body path; orbit with the mouse; docs/pictures.md)",
       ""},
  };
  for (auto& s : sample_option_specs()) specs.push_back(s);
  return Args("footfall plan --terrain F --start X,Y,YAW --goal X,Y [options] --out plan.json",
              "Plans footsteps to a goal: an OMPL body path, then the step loop with a scorer.",
              std::move(specs));
}

}  // namespace

int plan_command(std::span<char* const> argv) {
  Args a = plan_args();
  a.parse(argv);
  if (a.help_requested()) {
    std::cout << a.help();
    return 0;
  }
  if (a.given("preset")) {
    for (const char* o : {"terrain", "start", "goal", "scorer", "out", "format", "png", "svg",
                          "robot", "com", "grid"})
      if (a.given(o))
        throw Error(std::string("option '--") + o + "' does not apply to --preset scorers");
    ScorerComparisonOptions c;
    c.suite_path = data_file("suites/scorers.json");
    if (a.given("weights")) c.weights_path = a.str("weights");
    c.pairs = static_cast<int>(a.integer("pairs"));
    c.threads = static_cast<int>(a.integer("threads"));
    c.seed = a.seed("seed");
    if (a.given("steps")) c.max_steps = static_cast<int>(a.integer("steps"));
    c.lookahead_steps = static_cast<int>(a.integer("lookahead"));
    return compare_scorers(c, a.flag("quiet"), a.given("json") ? a.str("json") : "");
  }
  for (const char* o : {"terrain", "start", "goal"})
    if (!a.given(o)) throw Error(std::string("footfall plan needs --") + o);
  planners::PlanRequest q;
  q.robot = robot_preset(a.str("robot"));
  q.com_rule = com_rule_from_string(a.str("com"));
  q.grid = a.str("grid");
  const auto start = number_list(a, "start", 3);
  const auto goal = number_list(a, "goal", 2);
  q.start = {start[0], start[1], start[2]};
  q.goal = {goal[0], goal[1]};
  q.goal_tolerance_m = a.number("tolerance");
  q.max_steps = static_cast<int>(a.integer("steps"));
  q.max_time_s = a.number("time");
  q.lookahead_steps = static_cast<int>(a.integer("lookahead"));
  q.body_path.planner = planners::body_path_planner_from_string(a.str("body-planner"));
  q.search = planners::footstep_search_from_string(a.str("search"));
  q.seed = a.seed("seed");
  for (const char* o : {"out", "png", "svg", "html"})  // before planning, not after
    if (a.given(o)) io::check_output_file(a.str(o), std::string("option '--") + o + "'");
  const ScorerKind scorer = scorer_kind_from_string(a.str("scorer"));
  std::shared_ptr<const WeightsFile> weights;
  if (a.given("weights") || scorer == ScorerKind::kLearned)
    weights = std::make_shared<const WeightsFile>(
        load_weights(a.given("weights") ? a.str("weights") : default_weights_path()));
  q.scorer = make_scorer(scorer, weights, q.robot);
  const terrain::Terrain t = load_terrain_file(a.str("terrain"));
  const auto map =
      std::make_shared<FootholdMap>(t.sample(sample_options(a, q.robot.grid_cell_m, q.robot)));
  q.map = map;
  const planners::PlanResult plan = planners::FootstepPlanner().plan(q);
  std::printf("%s: %s, %d steps, %.2f m to the goal, body path %.2f m, %.3f s (%s)\n",
              std::string(to_string(plan.status)).c_str(), std::string(to_string(scorer)).c_str(),
              plan.steps, plan.distance_to_goal_m, plan.path_length_m, plan.timings.total_s,
              plan.message.c_str());
  if (a.given("out")) {
    planners::StepTiming timing;
    timing.shift_s = a.number("shift-time");
    timing.swing_s = a.number("swing-time");
    planners::save_plan(a.str("out"), plan, q, planners::plan_format_from_string(a.str("format")),
                        timing);
  }
  if (a.given("png"))
    planners::write_plan_picture(a.str("png"), planners::PictureFormat::kPng, q, plan);
  if (a.given("svg"))
    planners::write_plan_picture(a.str("svg"), planners::PictureFormat::kSvg, q, plan);
  if (a.given("html")) viewer::write_plan_page(a.str("html"), q, plan);
  return 0;
}

}  // namespace footfall::cli
