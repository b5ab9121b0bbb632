#include "bilateral_nodes/setpoint_selector_node.hpp"

#include "bilateral_app/convert.hpp"
#include "bilateral_dds/log.hpp"

namespace bilateral::nodes {
namespace WC = bilateral_msgs::msg::Warning_Constants;
using core::SelectorEventType;

SetpointSelectorNode::SetpointSelectorNode(const app::Scenario& sc, const app::SelectorConfig& cfg, Outputs out,
                                           Stamper stamp, std::string uav)
    : cfg_(cfg),
      out_(std::move(out)),
      stamp_(std::move(stamp)),
      // Conservative until /uav/safety_distance arrives; only values within [r_i, r_o] accepted.
      sel_(sc.map, cfg.params, sc.r_o, core::RsLimits{sc.r_i, sc.r_o}),
      watchdog_(cfg.state_timeout),
      period_(1.0 / cfg.rate_hz),
      sc_(sc),
      uav_(std::move(uav)),
      room_(app::fleet_room(sc, uav_)) {}

void SetpointSelectorNode::on_fleet_position(const bilateral_msgs::msg::FleetPosition& p, double t) {
  if (!cfg_.keep_apart || p.uav() == uav_ || p.room() != room_) return;
  others_[p.uav()] = OtherUav{app::vec2(p.position()), p.radius(), t};
  update_fleet_map(t);
}

void SetpointSelectorNode::update_fleet_map(double t) {
  for (auto it = others_.begin(); it != others_.end();)
    it = t - it->second.t > cfg_.fleet_timeout ? others_.erase(it) : std::next(it);
  bool changed = others_.size() != in_map_.size();
  for (const auto& [name, o] : others_) {
    const auto it = in_map_.find(name);
    changed = changed || it == in_map_.end() || (it->second - o.at).norm() >= 0.02;
  }
  if (!changed) return;
  in_map_.clear();
  std::vector<std::pair<core::Vec2, double>> discs;
  for (const auto& [name, o] : others_) {
    in_map_[name] = o.at;
    discs.emplace_back(o.at, o.radius);
  }
  if (discs.empty()) {
    sel_.set_map(sc_.map);
    fleet_map_.reset();
    return;
  }
  auto next = std::make_unique<core::ObstacleMap>(sc_.map.with_discs(discs));
  sel_.set_map(*next);
  fleet_map_ = std::move(next);
}

void SetpointSelectorNode::warn(uint8_t code, uint8_t severity, bool active, const core::Vec2& where,
                                const std::string& text, double t) {
  auto w = app::make_warning(code, severity, active, where, "setpoint_selector", text);
  w.header().stamp(stamp_(t));
  out_.warning(w);
}

void SetpointSelectorNode::select(double t) {
  if (!x_c_) return;
  const core::SetpointOutput o = sel_.update(*x_c_, t);
  for (const auto& e : sel_.take_events()) {
    switch (e.type) {
      case SelectorEventType::HelpRequested:
        LOG_INFO("blocked: help requested" << (e.repeat ? " again" : "") << " at (" << e.position.x() << ", "
                                           << e.position.y() << "), r_s " << sel_.r_s());
        warn(WC::HELP_REQUESTED_BLOCKED, WC::SEVERITY_WARNING, true, e.position,
             "no progress at r_s = " + std::to_string(sel_.r_s()) + " m: lower the safety distance", t);
        break;
      case SelectorEventType::HelpCleared:
        warn(WC::HELP_REQUESTED_BLOCKED, WC::SEVERITY_INFO, false, e.position, "moving again", t);
        break;
      case SelectorEventType::BreachStarted:
      case SelectorEventType::BreachEnded:
        if (cfg_.breach_warnings) {
          const bool on = e.type == SelectorEventType::BreachStarted;
          warn(WC::SAFETY_DISTANCE_BREACHED, WC::SEVERITY_INFO, on, e.position,
               on ? "d_obs(x_c) < r_s: relocating x_c" : "back outside the r_s band", t);
        }
        break;
      case SelectorEventType::TargetReached:
        LOG_INFO("target reached at (" << e.position.x() << ", " << e.position.y() << ")");
        warn(WC::TARGET_REACHED, WC::SEVERITY_INFO, true, e.position, "target reached", t);
        break;
    }
  }
  bilateral_msgs::msg::Setpoint s;
  s.header().frame_id("map");
  s.header().stamp(stamp_(t));
  s.x_c_measured(app::point(o.x_c_measured, z_));
  s.x_c(app::point(o.x_c, z_));
  s.x_p(app::point(o.x_p, z_));
  s.x_sp(app::point(o.x_sp, z_));
  s.r_s(o.r_s);
  s.d_obs(o.d_obs);
  s.path_index(static_cast<uint32_t>(o.path_index));
  s.relocated(o.relocated);
  s.double_relocated(o.double_relocated);
  s.r_max_limited(o.r_max_limited);
  s.target_reached(o.target_reached);
  s.blocked(o.blocked);
  s.hover(o.hover);
  out_.setpoint(s);
}

void SetpointSelectorNode::on_state(const nav_msgs::msg::Odometry& o, double t) {
  if (!others_.empty()) update_fleet_map(t);  // one gone quiet is no obstacle
  x_c_ = app::vec2(o.pose().pose().position());
  z_ = o.pose().pose().position().z();
  if (watchdog_.feed(t) == core::StreamWatchdog::Edge::Back) {
    LOG_INFO("state is back");
    warn(WC::STATE_LOST, WC::SEVERITY_INFO, false, *x_c_, "state feedback restored", t);
  }
  // The rate is kept on the state stream's own clock (its header stamps, the arrival time for an
  // unstamped stream): which samples are selected is then a function of the stream, not of when
  // each sample happened to arrive (a sample delayed by a few ms on the way would otherwise be
  // selected instead of the next and shift every later selection by one sample, which no replay
  // of the recording could reproduce). A 2 ms slack keeps a 100 Hz stream at exactly every
  // second sample; a clock that went back (a restarted source) starts a new phase.
  const double stamp = app::stamp_seconds(o.header().stamp());
  const double pace = stamp > 0 ? stamp : t;
  if (pace - last_selected_pace_ >= period_ - 0.002 || pace < last_selected_pace_) {
    last_selected_pace_ = pace;
    select(t);
  }
}

void SetpointSelectorNode::on_path(const nav_msgs::msg::Path& p, double t) {
  sel_.set_path(app::from_path(p), t);
  LOG_INFO("new path with " << p.poses().size() << " points");
  if (!watchdog_.lost()) select(t);
}

void SetpointSelectorNode::on_safety_distance(const bilateral_msgs::msg::SafetyDistance& r, const std::string& writer,
                                              double t) {
  if (!sel_.set_r_s(r.r_s(), t)) {
    const std::string who = (r.set_by().empty() ? std::string("an unnamed publisher") : "'" + r.set_by() + "'") +
                            (writer.empty() ? "" : " (DDS writer " + writer + ")");
    LOG_WARN("refused r_s from " << who << ": " << sel_.last_refusal() << "; keeping " << sel_.r_s() << " m");
    warn(WC::UNSAFE_VALUE_REFUSED, WC::SEVERITY_WARNING, true, x_c_.value_or(core::Vec2(0, 0)),
         "refused r_s from " + who + ": " + sel_.last_refusal(), t);
    return;
  }
  LOG_INFO("r_s = " << r.r_s() << " m (level " << int(r.level()) << " of " << int(r.level_count()) << ")");
  if (!watchdog_.lost()) select(t);
}

void SetpointSelectorNode::tick(double t) {
  if (!x_c_) return;
  if (watchdog_.check(t) == core::StreamWatchdog::Edge::Lost) {
    LOG_WARN("no state for " << (t - watchdog_.last()) << " s: hover");
    warn(WC::STATE_LOST, WC::SEVERITY_ERROR, true, *x_c_, "state feedback lost: hovering", t);
  }
  if (!watchdog_.lost()) return;
  // Hold the last known position; the core is not stepped on stale state (it would take the
  // standstill for a blockage).
  bilateral_msgs::msg::Setpoint s;
  s.header().frame_id("map");
  s.header().stamp(stamp_(t));
  s.x_c_measured(app::point(*x_c_, z_));
  s.x_c(app::point(*x_c_, z_));
  s.x_p(app::point(*x_c_, z_));
  s.x_sp(app::point(*x_c_, z_));
  s.r_s(sel_.r_s());
  s.hover(true);
  out_.setpoint(s);
}

}  // namespace bilateral::nodes
