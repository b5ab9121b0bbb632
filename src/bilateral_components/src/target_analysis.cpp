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
    : sc_(sc), hard_(uniform_grid(sc, sc.hard_clearance)), wide_(uniform_grid(sc, sc.r_o)) {
  hard_planner_ = std::make_unique<core::AStarPlanner>(hard_);
  wide_planner_ = std::make_unique<core::AStarPlanner>(wide_);
  options_.redefined_clearance = sc.hold_clearance;
}

TargetAnalysis TargetAnalyser::analyse(const core::Vec2& start, const core::Vec2& target) {
  TargetAnalysis a;
  const core::PlanResult r = hard_planner_->plan(start, target, options_);
  if (r.status == core::PlanStatus::StartBlocked || r.points.empty()) {
    a.goal = target;
    a.needs_help = true;
    return a;
  }
  a.reachable = r.status == core::PlanStatus::Reached;
  a.goal = a.reachable ? target : r.points.back();
  const core::PlanResult w = wide_planner_->plan(start, a.goal, options_);
  a.needs_help = w.status != core::PlanStatus::Reached || sc_.map.d_obs(a.goal) < sc_.r_o;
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
