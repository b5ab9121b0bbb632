#include "bilateral_core/simulated_operator.hpp"

#include "bilateral_core/errors.hpp"

namespace bilateral::core {

void SimulatedOperatorParams::validate() const {
  namespace d = operator_decl;
  // An absent operator (< 0) never reacts; a present one within the profiles' range.
  if (!(reaction_time < 0)) require(d::reaction_time_attentive, reaction_time);
  require(d::step_interval, step_interval);
  require(d::arm_time, arm_time);
  require(d::top_level, top_level);
  require(d::min_level, min_level);
  if (min_level > top_level) throw ParameterError("min_level", "must be at most the top level");
  require(d::raise_distance, raise_distance);
  require(d::clear_distance, clear_distance);
  require(d::moved_on, moved_on);
}

SimulatedOperator::SimulatedOperator(SimulatedOperatorParams p) : p_(p) { p_.validate(); }

void SimulatedOperator::on_help_cue(double) { help_cue_ = true; }

void SimulatedOperator::set_pose(Pose p) {
  if (p == pose_) return;
  if (p == Pose::Fist) ++interventions_;
  pose_ = p;
  events_.push_back(p);
}

void SimulatedOperator::arm_for(Phase next, double t) {
  // Roll to one end first (0 to lower, 18 to raise) and hold it for a few Myo samples, so the
  // parameter handler anchors the fist there and each roll step is one level.
  roll_ = next == Phase::Lowering ? 0 : 18;
  armed_ = next;
  phase_ = Phase::Arming;
  phase_t_ = t;
}

OperatorInputs SimulatedOperator::update(double t, const std::optional<Vec2>& x_c, const std::optional<Vec2>& x_p,
                                         double d_obs_x_c, int level) {
  switch (phase_) {
    case Phase::Idle:
      if (help_cue_ && p_.reaction_time >= 0 && x_c) {
        phase_ = Phase::Reacting;
        phase_t_ = t;
      }
      help_cue_ = false;
      break;
    case Phase::Reacting:
      if (t - phase_t_ >= p_.reaction_time && x_c && x_p) {
        help_x_c_ = *x_c;
        help_x_p_ = *x_p;
        arm_for(Phase::Lowering, t);
      }
      break;
    case Phase::Arming:
      if (t - phase_t_ >= p_.arm_time) {
        set_pose(Pose::Fist);
        phase_ = armed_;
        last_step_t_ = t;
      }
      break;
    case Phase::Lowering:
      if (x_p && (*x_p - help_x_p_).norm() > p_.moved_on) {
        set_pose(Pose::Rest);  // it moves on: supervise the passage
        phase_ = Phase::Passing;
      } else if (t - last_step_t_ >= p_.step_interval) {
        last_step_t_ = t;
        if (level > p_.min_level && roll_ < 18) {
          ++roll_;  // one quantised roll step = one level down
        } else {
          set_pose(Pose::Rest);
          phase_ = Phase::Passing;
        }
      }
      help_cue_ = false;
      break;
    case Phase::Passing:
      if (x_c && (*x_c - help_x_c_).norm() > p_.raise_distance && d_obs_x_c > p_.clear_distance) {
        arm_for(Phase::Raising, t);
      } else if (help_cue_) {  // still blocked: lower further
        help_cue_ = false;
        if (x_p) help_x_p_ = *x_p;
        arm_for(Phase::Lowering, t);
      }
      break;
    case Phase::Raising:
      if (level >= p_.top_level || roll_ <= 0) {
        set_pose(Pose::Rest);
        phase_ = Phase::Idle;
        help_cue_ = false;
      } else if (t - last_step_t_ >= p_.step_interval / 2) {
        last_step_t_ = t;
        --roll_;
      }
      break;
  }
  OperatorInputs out;
  out.pose = pose_;
  out.roll = roll_;
  out.gesture_events.swap(events_);
  return out;
}

}  // namespace bilateral::core
