#pragma once
// The footstep search's engine (private): its storage is reserved once and
// reused by every search it runs (the receding driver runs many).

#include <array>
#include <chrono>
#include <optional>
#include <vector>

#include "footfall/model/action_grid.hpp"
#include "footfall/planners/footstep_search.hpp"
#include "search_cost.hpp"
#include "search_lattice.hpp"

namespace footfall::planners::detail {

/// A stable successor, evaluated but not yet relaxed.
struct Candidate {
  LatticeKey key{};
  double h{0.0};
  double distance_m{0.0};
  int action{-1};
  bool goal{false};
};

/// How one pass of the weight schedule ended.
enum class PassEnd : std::uint8_t { kSolved, kEmpty, kStopped };

class SearchEngine {
 public:
  /// Validates `options` and reserves storage against its budgets.
  explicit SearchEngine(const SearchOptions& options);

  SearchResult run(const StepModel& model, const State& start, const Eigen::Vector2d& goal,
                   double goal_tolerance_m, const Scorer& scorer, std::uint64_t seed);

 private:
  using Clock = std::chrono::steady_clock;

  void reset(const StepModel& model, const State& start, const Eigen::Vector2d& goal,
             double goal_tolerance_m, const Scorer& scorer, std::uint64_t seed);
  PassEnd improve();
  void expand(std::int32_t n);
  const State& state_of(std::int32_t n);
  void relax(std::int32_t parent, const Candidate& c, double cost);
  std::int32_t add_node(std::int32_t parent, const Candidate& c, double g);
  void lower_weight();
  double since_start() const { return std::chrono::duration<double>(Clock::now() - t0_).count(); }
  std::size_t open_count() const { return heap_.size() + incons_.size(); }
  bool better_partial(const Node& a, const Node& b) const;
  SearchResult finish(const State& start) const;
  void fill_plan(std::int32_t end, const State& start, SearchResult& r) const;

  SearchOptions options_;
  std::vector<Node> nodes_;
  std::vector<State> states_;
  std::vector<std::int32_t> incons_;
  NodeTable table_;
  OpenHeap heap_;
  std::array<Candidate, kMaxActions> candidates_{};
  std::array<double, kMaxActions> scores_{};
  std::array<double, kMaxActions> costs_{};
  std::array<int, kMaxActions> order_{};
  std::array<int, kMaxActions> action_order_{};
  Transition scratch_;

  // The problem being searched.
  const StepModel* model_{nullptr};
  const Scorer* scorer_{nullptr};
  std::optional<StepHeuristic> heuristic_;
  Lattice lattice_;
  double goal_tolerance_m_{0.0};
  Clock::time_point t0_{};
  double weight_{1.0};
  std::int32_t pass_{0};
  std::uint32_t serial_{0};
  int expansions_{0};
  int generated_{0};
  std::int32_t best_goal_{-1};
  std::int32_t best_partial_{0};
  SearchBudget stop_{SearchBudget::kNone};
  double first_cost_{0.0};
  double final_weight_{0.0};
  int passes_{0};
};

}  // namespace footfall::planners::detail
