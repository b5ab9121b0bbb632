#include "bilateral_app/target_analysis.hpp"

namespace bilateral::app {
namespace {
core::WeightGrid uniform_grid(const Scenario& sc, double clearance) {
  core::TravelWeightParams p;
  p.r_i = sc.r_i;
  p.r_o = sc.r_o;
  return core::WeightGrid(sc.map, p, core::RsMode::IgnoringRs, 0.0, true, clearance);
}
}  // namespace

TargetAnalyser::TargetAnalyser(const Scenario& sc)
    : sc_(sc),
      hard_reach_(core::DiscConnectivity::shared(sc.map, sc.hard_clearance)),
      wide_reach_(core::DiscConnectivity::shared(sc.map, sc.r_o)),
      hard_(uniform_grid(sc, sc.hard_clearance)) {
  hard_planner_ = std::make_unique<core::AStarPlanner>(hard_);
  options_.redefined_clearance = sc.hold_clearance;
}

TargetAnalysis TargetAnalyser::analyse(const core::Vec2& start, const core::Vec2& target) {
  TargetAnalysis a;
  a.reachable = hard_reach_->connected(start, target);
  a.goal = target;
  if (!a.reachable) {
    // Where the path generator will redefine it to: its own rule on its own grid.
    const core::PlanResult r = hard_planner_->plan(start, target, options_);
    if (r.status == core::PlanStatus::StartBlocked || r.points.empty()) {
      a.needs_help = true;
      return a;
    }
    a.goal = r.points.back();
  }
  a.needs_help = !wide_reach_->connected(start, a.goal) || sc_.map.d_obs(a.goal) < sc_.r_o;
  return a;
}

Outcome TargetAnalyser::derived_outcome(const TargetAnalysis& a, bool operator_absent) const {
  if (operator_absent && a.needs_help) return Outcome::Blocked;
  return a.reachable ? Outcome::Reached : Outcome::Redefined;
}

Outcome expected_outcome(const Scenario& sc, bool scenario_targets, const TargetAnalysis& a, bool operator_absent,
                         const TargetAnalyser& analyser) {
  if (!scenario_targets || !sc.expect_given) return analyser.derived_outcome(a, operator_absent);
  if (operator_absent && sc.expect == Outcome::Reached && a.needs_help) return Outcome::Blocked;
  return sc.expect;
}

}  // namespace bilateral::app
