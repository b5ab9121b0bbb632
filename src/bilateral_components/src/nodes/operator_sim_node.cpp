#include "bilateral_nodes/operator_sim_node.hpp"

#include "bilateral_app/convert.hpp"
#include "bilateral_core/safety_limits.hpp"
#include "bilateral_dds/log.hpp"

namespace bilateral::nodes {
namespace WC = bilateral_msgs::msg::Warning_Constants;
namespace GC = bilateral_msgs::msg::Gesture_Constants;

OperatorSimNode::OperatorSimNode(const app::Scenario& sc, const app::OperatorConfig& cfg, app::TrialPlan plan,
                                 bool devices, Outputs out, Stamper stamp, double start_t)
    : sc_(sc),
      cfg_(cfg),
      plan_(std::move(plan)),
      devices_(devices),
      out_(std::move(out)),
      stamp_(std::move(stamp)),
      sim_(std::make_unique<core::SimulatedOperator>(cfg.params)),
      level_(sc.levels - 1),
      pose_(GC::REST),
      next_target_t_(start_t + cfg.start_delay),
      hand_(plan_.start.head<2>()) {}

void OperatorSimNode::set_pose(uint8_t new_pose, double t) {  // a pose change is a gesture event
  if (new_pose == pose_) return;
  if (devices_) {  // myo_driver sees the change at its next poll and makes the event
    pose_ = new_pose;
    return;
  }
  bilateral_msgs::msg::Gesture g;
  g.header().frame_id("map");
  g.header().stamp(stamp_(t));
  g.gesture(new_pose);
  g.previous(pose_);
  g.event_number(++gesture_number_);
  g.source("operator_sim");
  pose_ = new_pose;
  out_.gesture(g);
}

void OperatorSimNode::on_setpoint(const bilateral_msgs::msg::Setpoint& s, double /*t*/) {
  x_c_ = app::vec2(s.x_c_measured());
  x_p_ = app::vec2(s.x_p());
}

void OperatorSimNode::on_safety_distance(const bilateral_msgs::msg::SafetyDistance& r, double /*t*/) {
  if (!core::RsLimits{sc_.r_i, sc_.r_o}.accepts(r.r_s())) return;  // refused by the executor too
  level_ = r.level();
}

void OperatorSimNode::on_haptic(const bilateral_msgs::msg::HapticCue& c, double t) {
  if (c.warning_code() == WC::HELP_REQUESTED_BLOCKED) sim_->on_help_cue(t);
}

void OperatorSimNode::on_warning(const bilateral_msgs::msg::Warning& w, double /*t*/) {
  if (w.code() == WC::TARGET_REACHED && w.active()) reached_ = true;
}

void OperatorSimNode::on_target(const geometry_msgs::msg::PointStamped& /*target*/, double t) {
  confirm_deadline_ = -1;
  if (first_target_t_ < 0 && first_tick_t_ >= 0) first_target_t_ = t;
}

void OperatorSimNode::tick(double t) {
  if (next_target_t_ < -1e299) next_target_t_ = t + cfg_.start_delay;  // kStartAtFirstTick
  if (first_tick_t_ < 0) first_tick_t_ = t;
  if (confirm_deadline_ >= 0 && t >= confirm_deadline_ && select_t_ < 0 && next_target_ > 0) {
    // Not taken up: select the same target again, now.
    confirm_deadline_ = -1;
    --next_target_;
    next_target_t_ = t;
    ++reselections_;
    LOG_INFO(who_ << "no /uav/target " << cfg_.confirm_timeout << " s after the selection: selecting it again");
  }
  // Targets, one after the other: the next one once the UAV reports the last reached.
  if (reached_) {
    reached_ = false;
    if (next_target_ < plan_.targets.size()) next_target_t_ = t + cfg_.next_target_delay;
  }
  if (attention_) {
    // One supervisor for a fleet: act (and move the hands) only while this UAV is served; ask
    // while there is something to do here, let go when there is nothing.
    const bool wants = (next_target_ < plan_.targets.size() && t >= next_target_t_) || select_t_ >= 0 ||
                       release_t_ >= 0 || confirm_deadline_ >= 0 || !sim_->idle();
    if (!wants) {
      attention_->release(uav_);
      return;
    }
    if (!attention_->request(uav_)) return;
  }
  if (next_target_ < plan_.targets.size() && t >= next_target_t_ && select_t_ < 0) {
    const core::Vec2 target = plan_.targets[next_target_];
    if (cfg_.target_input == "click") {
      geometry_msgs::msg::PointStamped ps;
      ps.header().frame_id("map");
      ps.header().stamp(stamp_(t));
      ps.point(app::point(target));
      out_.click(ps);
      ++next_target_;
      next_target_t_ = 1e300;
      confirm_deadline_ = t + cfg_.confirm_timeout;
      LOG_INFO(who_ << "clicked target (" << target.x() << ", " << target.y() << ")");
    } else {
      hand_ = target;  // point at it, then spread the fingers
      select_t_ = t + 0.3;
    }
  }
  if (release_t_ >= 0 && t >= release_t_) {
    set_pose(GC::REST, t);
    release_t_ = -1;
  }
  if (select_t_ >= 0 && t >= select_t_) {
    set_pose(GC::FINGERS_SPREAD, t);
    if (devices_) {
      release_t_ = t + 0.35;  // held long enough for a 10 Hz poll to see it
    } else {
      set_pose(GC::REST, t);  // on DDS an event is an event
    }
    select_t_ = -1;
    ++next_target_;
    next_target_t_ = 1e300;
    confirm_deadline_ = t + cfg_.confirm_timeout;
    LOG_INFO(who_ << "selected target (" << hand_.x() << ", " << hand_.y() << ") with fingers-spread");
  }
  // Help: the simulated supervisor decides; its Myo inputs go out as a real Myo's would.
  const int before = sim_->interventions();
  const core::OperatorInputs in = sim_->update(t, x_c_, x_p_, x_c_ ? sc_.map.d_obs(*x_c_) : 0.0, level_);
  if (!devices_) {
    for (core::Pose g : in.gesture_events) set_pose(static_cast<uint8_t>(g), t);
  } else if (release_t_ < 0) {
    // A Myo streamer reports the pose held now, not events: follow the supervisor's current
    // pose (after a fingers-spread hold, whatever it decided meanwhile).
    set_pose(static_cast<uint8_t>(in.pose), t);
  }
  if (sim_->interventions() > before) LOG_INFO(who_ << "fist: adjusting r_s from level " << level_);
  roll_ = in.roll;
  if (devices_) return;
  // The devices stream continuously: hand at hand_rate_hz, Myo at its rate.
  geometry_msgs::msg::PointStamped h;
  h.header().frame_id("map");
  h.header().stamp(stamp_(t));
  h.point(app::point(hand_, 1.2));
  out_.hand(h);
  if (t - last_myo_t_ >= 1.0 / cfg_.myo_rate_hz - 1e-9) {
    last_myo_t_ = t;
    bilateral_msgs::msg::MyoState s;
    s.header().frame_id("map");
    s.header().stamp(stamp_(t));
    s.pose(pose_);
    s.arm(bilateral_msgs::msg::MyoState_Constants::ARM_RIGHT);
    s.unlocked(true);
    s.roll(static_cast<uint8_t>(roll_));
    s.pitch(9);
    s.yaw(9);
    s.on_arm(true);
    out_.myo(s);
  }
}

}  // namespace bilateral::nodes
