// What a target asks of the UAV, from the map alone (no component's claim): whether it can be
// reached at all (a corridor of width 2 hard_clearance, decided by the geometry with
// core::DiscConnectivity, not by the planner, so a door the planner misjudges is caught),
// whether it can be reached without help (a corridor of width 2 r_o, where the executor never
// blocks), and, if it is unreachable, the redefined target the path generator will use (thesis
// III-C: the planner's own rule, with the same clearances). The referee's expectations come
// from here.
#pragma once
#include <memory>

#include "bilateral_app/scenario.hpp"
#include "bilateral_core/astar.hpp"
#include "bilateral_core/disc_connectivity.hpp"

namespace bilateral::app {

struct TargetAnalysis {
  bool reachable = false;   // a path exists at the hard clearance
  bool needs_help = false;  // no path keeps r_o from the walls: r_s must be lowered on the way
  core::Vec2 goal{0, 0};    // the target, or its redefinition when unreachable
};

/// Not thread-safe (planner state): one per thread.
class TargetAnalyser {
 public:
  explicit TargetAnalyser(const Scenario& sc);
  TargetAnalysis analyse(const core::Vec2& start, const core::Vec2& target);
  /// The outcome a trial to `target` should have: unreachable -> redefined; an absent operator
  /// where help is needed -> blocked; otherwise reached. A scenario's `expect` overrides this
  /// for its own targets (see expected_outcome).
  Outcome derived_outcome(const TargetAnalysis& a, bool operator_absent) const;

 private:
  const Scenario& sc_;
  std::shared_ptr<const core::DiscConnectivity> hard_reach_, wide_reach_;  // corridors of 2 hard_clearance / 2 r_o
  core::WeightGrid hard_;                                                  // for the redefinition only
  std::unique_ptr<core::AStarPlanner> hard_planner_;
  core::AStarOptions options_;
};

/// The expected outcome of a trial: the scenario's `expect` for its own targets (an absent
/// operator turns `reached` into `blocked` where the target needs help), the derived one for
/// random trials.
Outcome expected_outcome(const Scenario& sc, bool scenario_targets, const TargetAnalysis& a, bool operator_absent,
                         const TargetAnalyser& analyser);

}  // namespace bilateral::app
