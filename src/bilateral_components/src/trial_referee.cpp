#include "bilateral_app/trial_referee.hpp"

#include <algorithm>

namespace bilateral::app {

RefereeParams RefereeParams::from(const Scenario& sc, double timeout) {
  RefereeParams p;
  p.reach_tolerance = sc.reach_tolerance;
  p.uav_radius = sc.uav_radius;
  p.timeout = timeout > 0 ? timeout : sc.trial_timeout_s;
  return p;
}

TrialReferee::TrialReferee(const Scenario& sc, RefereeParams p) : sc_(sc), p_(p), r_s_(sc.r_o) {}

void TrialReferee::begin(double t, const core::Vec2& start, const core::Vec2& target, const TargetAnalysis& analysis,
                         Outcome expected) {
  const bool contact = contact_pending_;
  const double min_clear = v_.min_clearance;  // samples before the first trial count for it
  v_ = TrialVerdict{};
  v_.min_clearance = active_ || finished_ ? std::numeric_limits<double>::infinity() : min_clear;
  v_.start = start;
  v_.target = target;
  v_.goal = analysis.goal;
  v_.expected = expected;
  v_.t_start = t;
  last_ = start;
  target_unreachable_ = !analysis.reachable;
  active_ = true;
  finished_ = false;
  help_active_ = false;
  arrived_ = Outcome::NotRun;
  have_anchor_ = false;
  contact_pending_ = false;
  if (contact) finish(t, Outcome::Collided);
}

void TrialReferee::on_state(double t, const core::Vec2& x_c, double speed) {
  const double d = sc_.map.d_obs(x_c);
  const bool contact = d < p_.uav_radius + p_.contact_tolerance;
  last_ = x_c;
  if (!active_) {
    if (!finished_) v_.min_clearance = std::min(v_.min_clearance, d);  // before the first trial
    if (contact) contact_pending_ = true;
    return;
  }
  v_.min_clearance = std::min(v_.min_clearance, d);
  v_.max_incursion = std::max(v_.max_incursion, r_s_ - d);
  if (contact) {
    finish(t, Outcome::Collided);
    return;
  }
  if (!have_anchor_ || (x_c - anchor_).norm() > p_.rest_radius) {
    anchor_ = x_c;
    anchor_t_ = t;
    have_anchor_ = true;
  }
  Outcome arrival = Outcome::NotRun;
  if ((x_c - v_.target).norm() < p_.reach_tolerance) {
    arrival = Outcome::Reached;
  } else if (target_unreachable_ && (x_c - v_.goal).norm() < p_.reach_tolerance && speed < p_.rest_speed) {
    arrival = Outcome::Redefined;
  }
  if (arrival == Outcome::NotRun) return;
  if (!p_.run_to_timeout) {
    finish(t, arrival);
  } else if (arrived_ == Outcome::NotRun) {
    arrived_ = arrival;
    arrived_t_ = t;
  }
}

void TrialReferee::on_collision_report(double t, const core::Vec2&, double impact_speed) {
  v_.crash_reported = true;
  v_.impact_speed = impact_speed;
  if (active_) {
    finish(t, Outcome::Collided);
  } else {
    contact_pending_ = true;
  }
}

void TrialReferee::on_help(double, bool active) {
  if (!active_) return;
  if (active) ++v_.help_requests;
  help_active_ = active;
}

void TrialReferee::tick(double t) {
  if (!active_ || t - v_.t_start < p_.timeout) return;
  if (arrived_ != Outcome::NotRun) {  // run_to_timeout: held its goal until the end
    finish(t, arrived_);
    v_.t_end = arrived_t_;
    return;
  }
  const bool at_rest = have_anchor_ && t - anchor_t_ >= p_.rest_time;
  finish(t, at_rest && help_active_ ? Outcome::Blocked : Outcome::TimedOut);
}

void TrialReferee::abort(double t) {
  if (active_) finish(t, Outcome::TimedOut);
}

void TrialReferee::interrupt(double t) {
  if (active_) finish(t, Outcome::Interrupted);
}

void TrialReferee::finish(double t, Outcome o) {
  v_.outcome = o;
  v_.t_end = t;
  v_.end = last_;
  active_ = false;
  finished_ = true;
}

}  // namespace bilateral::app
