#include "bilateral_nodes/path_generator_node.hpp"

#include <algorithm>
#include <cmath>

#include "bilateral_app/convert.hpp"
#include "bilateral_core/safety_limits.hpp"
#include "bilateral_dds/log.hpp"

namespace bilateral::nodes {
namespace WC = bilateral_msgs::msg::Warning_Constants;

PathGeneratorNode::PathGeneratorNode(const app::Scenario& sc, const app::PlannerConfig& cfg, Outputs out, Stamper stamp,
                                     std::string uav)
    : sc_(sc),
      cfg_(cfg),
      out_(std::move(out)),
      stamp_(std::move(stamp)),
      r_s_(sc.r_o),
      uav_(std::move(uav)),
      room_(app::fleet_room(sc, uav_)) {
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

void PathGeneratorNode::publish_path(const std::vector<core::Vec2>& points, double t) {
  last_path_ = points;
  auto path = app::to_path(points, cfg_.flight_height);
  path.header().stamp(stamp_(t));
  for (auto& ps : path.poses()) ps.header().stamp(path.header().stamp());
  out_.path(path);
}

void PathGeneratorNode::plan(double t) {
  if (!target_ || !state_) {
    pending_ = target_.has_value();
    return;
  }
  pending_ = false;
  const auto r = planner_->plan(*state_, *target_, cfg_.astar);  // on the map alone
  if (r.status == core::PlanStatus::StartBlocked) {
    LOG_WARN("no traversable node near the UAV: no path");
    return;
  }
  static_path_ = r.points;
  std::optional<core::PlanResult> around;  // on the map with the fleet's other UAVs
  if (traffic_planner_) around = traffic_planner_->plan(*state_, *target_, cfg_.astar);
  if (around && r.status == core::PlanStatus::Reached && around->status != core::PlanStatus::Reached) {
    // Only another UAV blocks the way (or stands too close to start from): hold here (an
    // empty path: the executor hovers where it is), and go on when a plan around it reaches
    // the target. Going to the closest point instead would walk into the passage the other UAV
    // needs to leave by.
    if (!waiting_for_uav_) {
      warn(WC::WAY_BLOCKED_BY_UAV, true, *state_, "another UAV blocks the way: holding, re-planning as it moves", t);
      LOG_WARN("another UAV blocks the way to (" << target_->x() << ", " << target_->y() << "): holding");
      publish_path({}, t);
      waiting_since_ = t;
    }
    waiting_for_uav_ = true;
    return;
  }
  backing_off_ = false;
  if (waiting_for_uav_) {
    waiting_for_uav_ = false;
    warn(WC::WAY_BLOCKED_BY_UAV, false, *state_, "the way is clear again", t);
  }
  const core::PlanResult& flown = around && around->status != core::PlanStatus::StartBlocked ? *around : r;
  ++plans_;
  publish_path(flown.points, t);
  LOG_INFO("path to (" << flown.points.back().x() << ", " << flown.points.back().y() << "): " << flown.points.size()
                       << " points, " << flown.length_m << " m, cost " << flown.cost << ", " << flown.expansions
                       << " expansions" << (around ? " (around the fleet)" : ""));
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
  // Paced on the state's own stamps (the arrival time for an unstamped stream), as the
  // selector's rate: which samples go out is a function of the stream, so a replay of a
  // recording repeats it. 2 ms: the 100 Hz stream's jitter; a clock gone back starts anew.
  const double stamp = app::stamp_seconds(o.header().stamp());
  const double pace = stamp > 0 ? stamp : t;
  if (pace - last_fleet_publish_ >= 1.0 / cfg_.fleet_rate_hz - 0.002 || pace < last_fleet_publish_) {
    last_fleet_publish_ = pace;
    const core::UavState x = app::from_odometry(o);  // its velocity in the map frame
    bilateral_msgs::msg::FleetPosition p;
    p.header().stamp(o.header().stamp());
    p.header().frame_id("map");
    p.uav(uav_);
    p.room(room_);
    p.position(o.pose().pose().position());
    p.velocity().x(x.velocity.x());
    p.velocity().y(x.velocity.y());
    p.velocity().z(x.velocity.z());
    p.radius(sc_.uav_radius);
    p.holding(waiting_for_uav_);
    out_.fleet_position(p);
  }
  if (track_.empty() || (*state_ - track_.back()).norm() >= 0.1) {
    track_.push_back(*state_);
    if (track_.size() > 40) track_.erase(track_.begin());
  }
  if (waiting_for_uav_ && !backing_off_) back_off_if_deadlocked(t);
  if (cfg_.keep_apart && t - last_fleet_plan_ >= 1.0 / cfg_.fleet_replan_hz && fleet_changed(t)) {
    last_fleet_plan_ = t;
    plan_around_fleet();
    // At the target there is nothing to plan; elsewhere the path follows the fleet.
    if (target_ && !pending_ && (*state_ - *target_).norm() > sc_.reach_tolerance) plan(t);
  }
  if (pending_) plan(t);
}

void PathGeneratorNode::on_fleet_position(const bilateral_msgs::msg::FleetPosition& p, double t) {
  if (p.uav() == uav_ || p.room() != room_) return;  // its own, back from the shared topic, or another room's
  others_[p.uav()] =
      OtherUav{app::vec2(p.position()), core::Vec2(p.velocity().x(), p.velocity().y()), p.radius(), t, p.holding()};
}

std::map<std::string, core::Vec2> PathGeneratorNode::uavs_near_way() const {
  // Only the UAVs near the way matter: within reach of the path the map alone gives (while
  // holding for one, that path still runs through it).
  const std::vector<core::Vec2>& way = static_path_.empty() ? last_path_ : static_path_;
  std::map<std::string, core::Vec2> near;
  for (const auto& [name, o] : others_) {
    const double reach = o.radius + cfg_.fleet_margin + sc_.uav_radius + sc_.r_o + 0.5;
    bool is_near = way.empty() || (way.front() - o.at).norm() < reach;
    for (std::size_t k = 1; !is_near && k < way.size(); ++k)
      is_near = (core::closest_point(core::Segment{way[k - 1], way[k]}, o.at) - o.at).norm() < reach;
    if (is_near) near[name] = o.at;
  }
  return near;
}

void PathGeneratorNode::back_off_if_deadlocked(double t) {
  // Each waiting for the other: it holds for a higher UAV that holds too, near its way, for a
  // second. Then it gives way: back along its own track by fleet_retreat, if a plan around the
  // fleet reaches that point; it holds there until its way is clear.
  if (!traffic_planner_ || t - waiting_since_ < 1.0 || track_.size() < 2) return;
  bool deadlocked = false;
  for (const auto& [name, at] : planned_around_) {
    const auto it = others_.find(name);
    deadlocked = deadlocked || (it != others_.end() && it->second.holding && app::fleet_priority(name, uav_));
  }
  if (!deadlocked) return;
  // Walk the track back from here until fleet_retreat is covered (or it ends).
  core::Vec2 to = *state_;
  double covered = 0;
  for (std::size_t k = track_.size(); k-- > 0 && covered < cfg_.fleet_retreat;) {
    covered += (track_[k] - to).norm();
    to = track_[k];
  }
  const auto r = traffic_planner_->plan(*state_, to, cfg_.astar);
  if (r.status != core::PlanStatus::Reached) return;
  backing_off_ = true;
  LOG_WARN("holding in the way of a higher UAV that holds too: backing off to (" << to.x() << ", " << to.y() << ")");
  publish_path(r.points, t);
}

bool PathGeneratorNode::fleet_changed(double t) {
  for (auto it = others_.begin(); it != others_.end();)
    it = t - it->second.t > cfg_.fleet_timeout ? others_.erase(it) : std::next(it);
  const std::map<std::string, core::Vec2> near = uavs_near_way();
  if (near.size() != planned_around_.size()) return true;
  for (const auto& [name, at] : near) {
    const auto it = planned_around_.find(name);
    if (it == planned_around_.end() || (it->second - at).norm() >= cfg_.fleet_replan_distance) return true;
  }
  return false;
}

void PathGeneratorNode::plan_around_fleet() {
  planned_around_ = uavs_near_way();
  if (planned_around_.empty()) {
    traffic_planner_.reset();
    traffic_grid_.reset();
    traffic_map_.reset();
    return;
  }
  std::vector<std::pair<core::Vec2, double>> discs;
  for (const auto& [name, at] : planned_around_) {
    const OtherUav& o = others_.at(name);
    // Planned around a disc fleet_margin wider than the UAV: the planner keeps hard_clearance
    // from it, so two UAVs' centres stay 2 uav_radius + margin + (hard_clearance - uav_radius)
    // apart on their paths, and the disturbance has that margin to push them before they touch.
    const double radius = o.radius + cfg_.fleet_margin;
    discs.emplace_back(at, radius);
    if (!app::fleet_priority(name, uav_)) continue;
    // A UAV with the right of way: also where it goes within fleet_lookahead, so this one keeps
    // out of its way (prioritised planning: the lower one yields, the higher one's way stays
    // free, and two UAVs never both wait for each other at a passage).
    const double reach = o.v.norm() * cfg_.fleet_lookahead;
    const int steps = static_cast<int>(std::ceil(reach / 0.1));
    for (int k = 1; k <= steps; ++k) discs.emplace_back(at + o.v * (cfg_.fleet_lookahead * k / steps), radius);
  }
  traffic_map_ = std::make_unique<core::ObstacleMap>(sc_.map.with_discs(discs));
  traffic_grid_ = std::make_unique<core::WeightGrid>(app::make_weight_grid(sc_, cfg_, r_s_, traffic_map_.get()));
  traffic_planner_ = std::make_unique<core::AStarPlanner>(*traffic_grid_);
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
  if (traffic_planner_) plan_around_fleet();  // the same r_s around the fleet
  if (target_ && state_) ++replans_on_r_s_;
  plan(t);  // Fig. 7 left: the path follows r_s
}

}  // namespace bilateral::nodes
