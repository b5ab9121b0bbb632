// Operator-side logic of the master device (paper V, VI; thesis 3.3.3): the parameter handler
// (gestures + arm roll -> r_s levels), the task manager (hand position + fingers-spread, or a
// click -> target) and the haptic scheduler (warnings -> periodic cues). Time is injected.
#pragma once
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "bilateral_core/geometry.hpp"
#include "bilateral_core/param_decl.hpp"
#include "bilateral_core/safety_limits.hpp"

namespace bilateral::core {

/// Gesture codes, as bilateral_msgs/Gesture and the Myo SDK poses.
enum class Pose : uint8_t {
  Rest = 0,
  Fist = 1,
  WaveIn = 2,
  WaveOut = 3,
  FingersSpread = 4,
  DoubleTap = 5,
  Unknown = 255
};

// The parameter handler's parameters (parameter_handler's table; param_decl.hpp); r_i, r_o and
// the number of levels are the experiment's.
namespace handler_decl {
inline constexpr ParamDecl initial_level =
    integer_param("initial_level", -1, -1, 254, "-1: the top level (r_o), conservative; 0: r_i");
inline constexpr ParamDecl roll_steps_per_level =
    integer_param("roll_steps_per_level", 1, 1, 18, "quantised Myo roll steps (0..18) per level");
inline constexpr FlagDecl invert_roll{"invert_roll", false, "false: rolling to a higher roll value lowers r_s"};
}  // namespace handler_decl

struct ParameterHandlerParams {
  double r_i = experiment_decl::r_i.default_value;
  double r_o = experiment_decl::r_o.default_value;
  int levels = static_cast<int>(experiment_decl::levels.default_value);
  int initial_level = static_cast<int>(handler_decl::initial_level.default_value);
  int roll_steps_per_level = static_cast<int>(handler_decl::roll_steps_per_level.default_value);
  bool invert_roll = handler_decl::invert_roll.default_value;
  void validate() const;
};

/// Hold a fist to enable adjustment; while held, rolling the arm moves r_s one level per
/// roll_steps_per_level quantised roll steps, relative to the roll at the moment the fist
/// began. Releasing the fist disables adjustment and keeps the level. A wave-in / wave-out
/// gesture steps one level down / up at any time (the GUI's keys send these gestures).
class ParameterHandler {
 public:
  explicit ParameterHandler(ParameterHandlerParams p);
  /// Feed each Myo state (pose + quantised roll 0..18). Returns true when r_s changed.
  bool on_myo(Pose pose, int roll);
  /// One level down (-1) or up (+1), clamped. Returns true when r_s changed.
  bool step(int delta);
  bool set_level(int level);
  int level() const { return level_; }
  double r_s() const;
  double r_s_of(int level) const;
  bool adjusting() const { return adjusting_; }
  const ParameterHandlerParams& params() const { return p_; }

 private:
  ParameterHandlerParams p_;
  int level_ = 0;
  bool adjusting_ = false;
  int roll0_ = 0;
  int level0_ = 0;
  Pose last_pose_ = Pose::Rest;
};

namespace task_decl {
inline constexpr ParamDecl hand_timeout =
    positive_param("hand_timeout", 0.5, 60, "s", "an older hand position cannot select a target");
}  // namespace task_decl

struct TaskManagerParams {
  double hand_timeout = task_decl::hand_timeout.default_value;
  void validate() const;
};

/// Single-task task manager (paper II): the target is the hand position at the moment of a
/// fingers-spread gesture, or a clicked point.
class TaskManager {
 public:
  explicit TaskManager(TaskManagerParams p);
  void on_hand(const Vec2& position_map, double t);
  /// A gesture event; returns the new target for fingers-spread with a fresh hand position.
  std::optional<Vec2> on_gesture(Pose pose, double t);
  std::optional<Vec2> on_click(const Vec2& position_map, double t);
  std::optional<Vec2> target() const { return target_; }

 private:
  TaskManagerParams p_;
  std::optional<Vec2> hand_;
  double hand_t_ = -1e300;
  std::optional<Vec2> target_;
};

struct HapticCueOut {
  uint8_t pattern;  // 1 = pulse, 2 = wave
  uint8_t intensity;
  uint8_t warning_code;
  double t;
};

namespace haptic_decl {
// Thesis 3.3.3: "e.g. each 3 s".
inline constexpr ParamDecl period =
    positive_param("period", 3.0, 600, "s", "between cues while a condition holds (thesis 3.3.3)");
inline constexpr ParamDecl intensity = integer_param("intensity", 255, 1, 255, "peak PWM duty of a cue");
}  // namespace haptic_decl

struct HapticSchedulerParams {
  double period = haptic_decl::period.default_value;
  uint8_t intensity = static_cast<uint8_t>(haptic_decl::intensity.default_value);
  void validate() const;
};

/// A warning that holds gives one cue at once and then one every period; a solved one, none.
/// Repeated "still active" warnings do not restart the period. Pattern per warning code:
/// help requests -> wave (pattern 2), everything else -> pulse (pattern 1).
class HapticScheduler {
 public:
  explicit HapticScheduler(HapticSchedulerParams p);
  void on_warning(uint8_t code, bool active, double t);
  /// Cues due at time t (call periodically).
  std::vector<HapticCueOut> tick(double t);
  bool any_active() const;
  static uint8_t pattern_for(uint8_t code);

 private:
  HapticSchedulerParams p_;
  std::map<uint8_t, double> next_cue_;  // active conditions -> time of their next cue
};

}  // namespace bilateral::core
