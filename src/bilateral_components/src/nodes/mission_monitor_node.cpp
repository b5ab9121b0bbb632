#include "bilateral_nodes/mission_monitor_node.hpp"

#include <cmath>
#include <cstdio>

#include "bilateral_app/convert.hpp"
#include "bilateral_core/safety_limits.hpp"

namespace bilateral::nodes {
namespace WC = bilateral_msgs::msg::Warning_Constants;
namespace GC = bilateral_msgs::msg::Gesture_Constants;

namespace {
app::RefereeParams referee_params(const app::Scenario& sc, const MissionMonitorNode::Options& o) {
  app::RefereeParams p = app::RefereeParams::from(sc, o.trial_timeout);
  p.run_to_timeout = o.run_to_timeout;
  return p;
}
}  // namespace

MissionMonitorNode::MissionMonitorNode(const app::Scenario& sc, app::TrialPlan plan, Options o, double start_t)
    : sc_(sc),
      plan_(std::move(plan)),
      o_(o),
      analyser_(sc),
      referee_(sc, referee_params(sc, o)),
      verdicts_(plan_.targets.size()),
      r_s_(sc.r_o),
      t0_(start_t) {
  for (std::size_t k = 0; k < verdicts_.size(); ++k) verdicts_[k].target = plan_.targets[k];
}

void MissionMonitorNode::on_target(const geometry_msgs::msg::PointStamped& tp, double t) {
  const core::Vec2 x_t = app::vec2(tp.point());
  for (std::size_t k = 0; k < verdicts_.size(); ++k) {
    if (static_cast<int>(k) <= current_ || (x_t - verdicts_[k].target).norm() >= 0.05) continue;
    if (referee_.active()) {  // the operator moved on before this trial ended
      referee_.abort(t);
      verdicts_[static_cast<std::size_t>(current_)] = referee_.verdict();
      judged_ = current_;
    }
    current_ = static_cast<int>(k);
    const core::Vec2 start = x_c_.value_or(plan_.start.head<2>());
    const app::TargetAnalysis a = analyser_.analyse(start, x_t);
    const app::Outcome expected = app::expected_outcome(sc_, o_.scenario_targets, a, o_.absent, analyser_);
    referee_.begin(t, start, x_t, a, expected);
    referee_.on_r_s(r_s_);
    settle_from_ = selector_reached_;
    if (o_.progress)
      std::fprintf(stderr, "[mission_monitor] trial %zu/%zu: target (%.2f, %.2f), expected %s%s\n", k + 1,
                   verdicts_.size(), x_t.x(), x_t.y(), app::to_string(expected),
                   a.reachable ? "" : " (unreachable: redefined by the map)");
    break;
  }
}

void MissionMonitorNode::on_state(const nav_msgs::msg::Odometry& o, double t) {
  x_c_ = app::vec2(o.pose().pose().position());
  x_c_t_ = t;
  const auto& v = o.twist().twist().linear();
  referee_.on_state(t, *x_c_, std::hypot(v.x(), v.y()));
  for (const auto& [name, other] : others_) judge_separation(other, t);
}

namespace {
// Both positions at most this old when their gap is judged: the other's at 50 Hz
// (path_generator.fleet_rate_hz), this one's at 100 Hz, both one hop late; older pairs (a lower
// fleet rate, a stalled stream) are not judged rather than judged wrong.
constexpr double kFresh = 0.05;
}  // namespace

void MissionMonitorNode::judge_separation(const OtherUav& o, double t) {
  if (!x_c_ || t - o.t > kFresh || t - x_c_t_ > kFresh) return;
  referee_.on_separation(t, (*x_c_ - o.at).norm() - o.radius - sc_.uav_radius);
}

void MissionMonitorNode::on_fleet_position(const bilateral_msgs::msg::FleetPosition& p, double t) {
  if (p.uav() == o_.uav || p.room() != app::fleet_room(sc_, o_.uav)) return;  // its own, or another room's
  OtherUav& o = others_[p.uav()];
  o = OtherUav{app::vec2(p.position()), p.radius(), t};
  judge_separation(o, t);
}

void MissionMonitorNode::on_warning(const bilateral_msgs::msg::Warning& w, double t) {
  if (w.code() == WC::HELP_REQUESTED_BLOCKED) referee_.on_help(t, w.active());
  if (w.code() == WC::TARGET_REACHED && w.active()) ++selector_reached_;
  if (w.code() == WC::COLLISION && w.active()) referee_.on_collision_report(t, app::vec2(w.position()), w.value());
}

void MissionMonitorNode::on_gesture(const bilateral_msgs::msg::Gesture& g, double /*t*/) {
  if (referee_.active() && g.gesture() == GC::FIST) referee_.on_intervention();
}

void MissionMonitorNode::on_safety_distance(const bilateral_msgs::msg::SafetyDistance& s, double /*t*/) {
  if (!core::RsLimits{sc_.r_i, sc_.r_o}.accepts(s.r_s())) return;  // never in force
  r_s_ = s.r_s();
  referee_.on_r_s(r_s_);
}

void MissionMonitorNode::abort(double t) {
  referee_.abort(t);
  if (current_ >= 0 && current_ > judged_) {  // the trial in flight keeps its (aborted) verdict
    verdicts_[static_cast<std::size_t>(current_)] = referee_.verdict();
    judged_ = current_;
  }
}
void MissionMonitorNode::interrupt(double t) { referee_.interrupt(t); }

MissionMonitorNode::Status MissionMonitorNode::judge(double t) {
  referee_.tick(t);
  if (current_ >= 0 && current_ > judged_ && referee_.finished()) {
    // A contact the state showed first: the simulator's crash report (reliable, with the impact
    // speed) may be a few milliseconds behind the best-effort state. Wait for it, at most 0.5 s
    // (a real drone sends none).
    const auto& pending = referee_.verdict();
    if (pending.collided() && !pending.crash_reported && !pending.uav_contact) {  // no simulator models UAVs meeting
      if (report_wait_until_ < 0) report_wait_until_ = t + 0.5;
      if (t < report_wait_until_) return Status::Running;
    }
    verdicts_[static_cast<std::size_t>(current_)] = referee_.verdict();
    judged_ = current_;
    const auto& v = verdicts_[static_cast<std::size_t>(current_)];
    if (o_.progress)
      std::fprintf(stderr, "[mission_monitor] trial %d: %s after %.1f s (expected %s)\n", current_ + 1,
                   app::to_string(v.outcome), v.time_to_goal(), app::to_string(v.expected));
    if (v.collided()) {
      if (o_.progress) std::fprintf(stderr, "[mission_monitor] crash: the run ends here\n");
      return Status::Done;
    }
    // A trial that ended without arriving (blocked, timed out) ends the series too: the
    // operator sets the next target only once the UAV has arrived, so nothing would follow.
    if (v.outcome != app::Outcome::Reached && v.outcome != app::Outcome::Redefined) {
      if (o_.progress && current_ + 1 < static_cast<int>(verdicts_.size()))
        std::fprintf(stderr, "[mission_monitor] trial %d ended %s: the run ends here\n", current_ + 1,
                     app::to_string(v.outcome));
      return Status::Done;
    }
    if (current_ + 1 == static_cast<int>(verdicts_.size())) {
      // The verdict is ours; the run still ends after the executor's own end-of-trial event
      // (its target tolerance is tighter than the reach tolerance). Bounded: 3 s.
      if (v.outcome != app::Outcome::Reached && v.outcome != app::Outcome::Redefined) return Status::Done;
      settle_until_ = t + 3.0;
    }
  }
  if (settle_until_ > 0) {
    if (selector_reached_ > settle_from_) return Status::Done;
    if (t > settle_until_) {
      if (o_.progress)
        std::fprintf(stderr, "[mission_monitor] no TARGET_REACHED from the executor within 3 s of the arrival\n");
      return Status::Done;
    }
    return Status::Running;
  }
  if (current_ < 0) {
    if (t - t0_ > o_.start_timeout) {
      if (o_.progress)
        std::fprintf(stderr, "[mission_monitor] no target within %.0f s: are the components running?\n",
                     o_.start_timeout);
      return Status::NoStart;
    }
    return Status::Running;
  }
  if (o_.progress && referee_.active() && t - last_progress_ >= 1.0 && x_c_) {
    last_progress_ = t;
    std::fprintf(stderr, "[mission_monitor] trial %d/%zu t=%5.1f s x_c=(%.2f, %.2f) d_obs=%.2f r_s=%.3f help=%d\n",
                 current_ + 1, verdicts_.size(), t - referee_.verdict().t_start, x_c_->x(), x_c_->y(),
                 sc_.map.d_obs(*x_c_), r_s_, referee_.verdict().help_requests);
  }
  return Status::Running;
}

}  // namespace bilateral::nodes
