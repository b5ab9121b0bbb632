#include "bilateral_nodes/path_generator_node.hpp"

#include <algorithm>

#include "bilateral_app/convert.hpp"
#include "bilateral_core/safety_limits.hpp"
#include "bilateral_dds/log.hpp"

namespace bilateral::nodes {
namespace WC = bilateral_msgs::msg::Warning_Constants;

PathGeneratorNode::PathGeneratorNode(const app::Scenario& sc, const app::PlannerConfig& cfg, Outputs out, Stamper stamp)
    : sc_(sc), cfg_(cfg), out_(std::move(out)), stamp_(std::move(stamp)), r_s_(sc.r_o) {
  rebuild();
}

void PathGeneratorNode::rebuild() {  // the weight table depends on r_s only in the "influenced" mode
  grid_ = std::make_unique<core::WeightGrid>(app::make_weight_grid(sc_, cfg_, r_s_));
  planner_ = std::make_unique<core::AStarPlanner>(*grid_);
}

void PathGeneratorNode::warn(uint8_t code, bool active, const core::Vec2& where, const std::string& text, double t) {
  auto w = app::make_warning(code, WC::SEVERITY_WARNING, active, where, "path_generator", text);
  w.header().stamp(stamp_(t));
  out_.warning(w);
}

void PathGeneratorNode::start(double t) {
  auto m = app::to_occupancy_grid(sc_.map);
  m.header().stamp(stamp_(t));
  out_.map(m);
  LOG_INFO("planning on '" << sc_.name << "' (" << grid_->grid().nx << " x " << grid_->grid().ny << " nodes, mode "
                           << core::to_string(cfg_.mode) << ")");
}

void PathGeneratorNode::plan(double t) {
  if (!target_ || !state_) {
    pending_ = target_.has_value();
    return;
  }
  pending_ = false;
  const auto r = planner_->plan(*state_, *target_, cfg_.astar);
  if (r.status == core::PlanStatus::StartBlocked) {
    LOG_WARN("no traversable node near the UAV: no path");
    return;
  }
  ++plans_;
  auto path = app::to_path(r.points, cfg_.flight_height);
  path.header().stamp(stamp_(t));
  for (auto& ps : path.poses()) ps.header().stamp(path.header().stamp());
  out_.path(path);
  LOG_INFO("path to (" << r.points.back().x() << ", " << r.points.back().y() << "): " << r.points.size() << " points, "
                       << r.length_m << " m, cost " << r.cost << ", " << r.expansions << " expansions");
  if (r.status == core::PlanStatus::TargetRedefined && cfg_.mode == core::RsMode::InfluencedByRs && r_s_ > sc_.r_i &&
      (help_active_ || reachable_at_r_i())) {
    // Influenced by r_s (Fig. 7 left), a passage that a lower r_s opens is a wall at this r_s:
    // the UAV waits at the closest point and asks the operator once (the feedback generator
    // repeats the cue while it holds), who lowers r_s; each step re-plans, and the path through
    // the passage withdraws the request.
    if (!help_active_)
      warn(WC::HELP_REQUESTED_BLOCKED, true, r.points.back(),
           "the target is reachable with a lower r_s: waiting at the closest point, lower r_s", t);
    help_active_ = true;
  } else if (r.status == core::PlanStatus::TargetRedefined) {
    warn(WC::TARGET_UNREACHABLE_REDEFINED, true, r.points.back(),
         "target unreachable: going to the closest reachable point", t);
  } else if (help_active_) {
    help_active_ = false;
    warn(WC::HELP_REQUESTED_BLOCKED, false, r.points.back(), "the path to the target is open at this r_s", t);
  }
}

bool PathGeneratorNode::reachable_at_r_i() {
  if (!planner_at_r_i_) {
    grid_at_r_i_ = std::make_unique<core::WeightGrid>(app::make_weight_grid(sc_, cfg_, sc_.r_i));
    planner_at_r_i_ = std::make_unique<core::AStarPlanner>(*grid_at_r_i_);
  }
  return planner_at_r_i_->plan(*state_, *target_, cfg_.astar).status == core::PlanStatus::Reached;
}

void PathGeneratorNode::on_state(const nav_msgs::msg::Odometry& o, double t) {
  state_ = app::vec2(o.pose().pose().position());
  if (pending_) plan(t);
}

void PathGeneratorNode::on_target(const geometry_msgs::msg::PointStamped& target, double t) {
  const core::Vec2 x_t = app::vec2(target.point());
  if (!sc_.map.bounds().contains(x_t) || !grid_->clear_enough(sc_.map.d_obs(x_t))) {
    ++rejected_;
    LOG_WARN("target (" << x_t.x() << ", " << x_t.y()
                        << ") rejected: outside the map or closer than the hard clearance " << sc_.hard_clearance
                        << " m to an obstacle");
    warn(WC::TARGET_REJECTED, true, x_t,
         "target outside the map or within the hard clearance of an obstacle: ignored, previous path kept", t);
    return;
  }
  target_ = x_t;
  plan(t);
}

void PathGeneratorNode::on_safety_distance(const bilateral_msgs::msg::SafetyDistance& r, double t) {
  if (!core::RsLimits{sc_.r_i, sc_.r_o}.accepts(r.r_s())) return;  // refused (and reported) by the executor
  if (cfg_.mode != core::RsMode::InfluencedByRs || r.r_s() == r_s_) return;
  r_s_ = r.r_s();
  // Only traversability follows r_s: the grid and the planner's tables are updated where it
  // changed, bit for bit a rebuild (make_weight_grid's clamp included), at a fraction of its cost.
  planner_->update(grid_->set_r_s(std::clamp(r_s_, sc_.r_i, sc_.r_o)));
  if (target_ && state_) ++replans_on_r_s_;
  plan(t);  // Fig. 7 left: the path follows r_s
}

}  // namespace bilateral::nodes
