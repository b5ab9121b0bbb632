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

// The simulated supervisor's parameters (operator_sim's table; param_decl.hpp). The reaction time
// is the chosen profile's (absent: < 0, never reacts).
namespace operator_decl {
inline constexpr ParamDecl reaction_time_attentive =
    real_param("reaction_time.attentive", 1.0, 0, 600, "s", "from a help cue to the first gesture (attentive)");
inline constexpr ParamDecl reaction_time_slow =
    real_param("reaction_time.slow", 4.0, 0, 600, "s", "the same for the slow profile (absent never reacts)");
inline constexpr ParamDecl step_interval =
    positive_param("step_interval", 0.2, 60, "s", "between one-level roll steps while lowering r_s");
inline constexpr ParamDecl arm_time =
    positive_param("arm_time", 0.35, 10, "s", "the arm held at its start roll before the fist");
inline constexpr ParamDecl min_level =
    integer_param("min_level", 0, 0, 254, "never lower r_s below this level (at most the top level)");
inline constexpr ParamDecl top_level = integer_param("top_level", 11, 1, 254, "the level r_s is raised back to");
inline constexpr ParamDecl raise_distance =
    positive_param("raise_distance", 1.0, 100, "m", "raise r_s once this far from where help was asked");
inline constexpr ParamDecl clear_distance =
    positive_param("clear_distance", 0.67, 100, "m", "... and d_obs(x_c) above this (r_o + 5 cm)");
inline constexpr ParamDecl moved_on =
    positive_param("moved_on", 0.5, 100, "m", "stop lowering once x_p has moved on this far");
}  // namespace operator_decl

struct SimulatedOperatorParams {
  double reaction_time = operator_decl::reaction_time_attentive.default_value;
  double step_interval = operator_decl::step_interval.default_value;
  double arm_time = operator_decl::arm_time.default_value;
  int min_level = static_cast<int>(operator_decl::min_level.default_value);
  int top_level = static_cast<int>(operator_decl::top_level.default_value);
  double raise_distance = operator_decl::raise_distance.default_value;
  double clear_distance = operator_decl::clear_distance.default_value;
  double moved_on = operator_decl::moved_on.default_value;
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
  /// Nothing to do: no help in progress and none felt that it would answer (the fleet's one
  /// operator turns to another UAV only then).
  bool idle() const { return phase_ == Phase::Idle && !(help_cue_ && p_.reaction_time >= 0); }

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
