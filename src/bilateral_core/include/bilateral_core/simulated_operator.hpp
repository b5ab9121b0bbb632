// A simulated supervisor's r_s decisions (used by operator_sim and the Monte Carlo runner):
// after a help cue and a reaction time it lowers r_s one level per step, through the Myo
// inputs a real operator produces (hold a fist, roll the arm one quantised step per level),
// until the furthest visible path point x_p moves on; once the UAV is through and clear of
// obstacles it raises r_s back to the top level. Time is injected.
#pragma once
#include <optional>
#include <vector>

#include "bilateral_core/geometry.hpp"
#include "bilateral_core/operator_logic.hpp"

namespace bilateral::core {

struct SimulatedOperatorParams {
  double reaction_time = 1.0;    // s from a help cue to the first gesture; < 0: absent (never reacts)
  double step_interval = 0.2;    // s between one-level roll steps while lowering
  double arm_time = 0.35;        // s the arm is held at its start roll before the fist
  int min_level = 0;             // never below this level
  int top_level = 11;            // the level to raise back to
  double raise_distance = 1.0;   // m from where help was asked before raising ...
  double clear_distance = 0.67;  // ... and d_obs(x_c) above this (r_o + 5 cm)
  double moved_on = 0.5;         // m: x_p has moved on (the passage is open) when this far from where it was
  void validate() const;
};

struct OperatorInputs {
  Pose pose = Pose::Rest;
  int roll = 0;                      // quantised 0..18
  std::vector<Pose> gesture_events;  // pose changes since the last update, in order
};

class SimulatedOperator {
 public:
  explicit SimulatedOperator(SimulatedOperatorParams p);
  void on_help_cue(double t);
  /// One decision step: what the operator sees (x_c, x_p, d_obs(x_c), the current level).
  OperatorInputs update(double t, const std::optional<Vec2>& x_c, const std::optional<Vec2>& x_p, double d_obs_x_c,
                        int level);
  int interventions() const { return interventions_; }  // fist sessions

 private:
  enum class Phase { Idle, Reacting, Arming, Lowering, Passing, Raising };
  void set_pose(Pose p);
  void arm_for(Phase next, double t);

  SimulatedOperatorParams p_;
  Phase phase_ = Phase::Idle, armed_ = Phase::Lowering;
  double phase_t_ = 0, last_step_t_ = 0;
  bool help_cue_ = false;
  Vec2 help_x_c_{0, 0}, help_x_p_{0, 0};
  Pose pose_ = Pose::Rest;
  int roll_ = 0;
  int interventions_ = 0;
  std::vector<Pose> events_;
};

}  // namespace bilateral::core
