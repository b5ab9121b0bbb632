#include "bilateral_app/trial_referee.hpp"

#include <algorithm>

#include "bilateral_core/contact.hpp"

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
  const double min_sep = v_.min_separation;
  const bool uav_contact = v_.uav_contact && contact;
  v_ = TrialVerdict{};
  v_.min_clearance = active_ || finished_ ? std::numeric_limits<double>::infinity() : min_clear;
  v_.min_separation = active_ || finished_ ? std::numeric_limits<double>::infinity() : min_sep;
  v_.uav_contact = uav_contact;
  v_.start = start;
  v_.target = target;
  v_.goal = analysis.goal;
  v_.expected = expected;
  v_.t_start = t;
  last_ = start;
  target_unreachable_ = !analysis.reachable;
  active_ = true;
  finished_ = false;
  arrived_ = Outcome::NotRun;
  needs_passage_ = analysis.reachable && analysis.needs_help;
  closest_before_window_ = (start - analysis.goal).norm();
  window_.clear();
  contact_pending_ = false;
  if (contact) finish(t, Outcome::Collided);
}

void TrialReferee::on_state(double t, const core::Vec2& x_c, double speed) {
  const double d = sc_.map.d_obs(x_c);
  const bool contact = core::touches(d, p_.uav_radius);  // the model's own definition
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
  window_.emplace_back(t, (x_c - v_.goal).norm());
  while (!window_.empty() && window_.front().first < t - p_.blocked_time) {
    closest_before_window_ = std::min(closest_before_window_, window_.front().second);
    window_.pop_front();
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
  if (finished_ && v_.collided()) return;  // the state showed the contact first: the report adds its speed
  if (active_) {
    finish(t, Outcome::Collided);
  } else {
    contact_pending_ = true;
  }
}

void TrialReferee::on_separation(double t, double gap) {
  const bool contact = gap < core::kContactTolerance;
  if (!active_) {
    if (!finished_) v_.min_separation = std::min(v_.min_separation, gap);  // before the first trial
    if (contact) {
      v_.uav_contact = true;
      contact_pending_ = true;
    }
    return;
  }
  v_.min_separation = std::min(v_.min_separation, gap);
  if (contact) {
    v_.uav_contact = true;
    finish(t, Outcome::Collided);
  }
}

void TrialReferee::on_help(double, bool active) {
  if (!active_) return;
  if (active) ++v_.help_requests;  // a count beside the verdict, not part of it
}

void TrialReferee::tick(double t) {
  if (!active_ || t - v_.t_start < p_.timeout) return;
  if (arrived_ != Outcome::NotRun) {  // run_to_timeout: held its goal until the end
    finish(t, arrived_);
    v_.t_end = arrived_t_;
    return;
  }
  // No progress: within the last blocked_time it came no closer, by progress_distance, than it
  // had come before (hover drift and a slow creep that adds up over a minute are no progress).
  double closest_in_window = std::numeric_limits<double>::infinity();
  for (const auto& [ts, d] : window_) closest_in_window = std::min(closest_in_window, d);
  const bool no_progress =
      t - v_.t_start >= p_.blocked_time && closest_in_window > closest_before_window_ - p_.progress_distance;
  finish(t, no_progress && needs_passage_ ? Outcome::Blocked : Outcome::TimedOut);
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
