// Operator-side logic of the master device (paper V, VI; thesis 3.3.3): the parameter handler
// (gestures + arm roll -> r_s levels), the task manager (hand position + fingers-spread, or a
// click -> target) and the haptic scheduler (warnings -> periodic cues). Time is injected.
#pragma once
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "bilateral_core/geometry.hpp"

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

struct ParameterHandlerParams {
  double r_i = 0.31;             // lowest r_s, metres
  double r_o = 0.62;             // highest r_s, metres
  int levels = 12;               // discrete levels (the Myo's quantised roll, paper VII-B)
  int initial_level = -1;        // -1 = the top level (r_o): conservative by default
  int roll_steps_per_level = 1;  // quantised roll steps (0..18) per r_s level
  bool invert_roll = false;      // false: rolling the arm to a higher roll value lowers r_s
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

struct TaskManagerParams {
  double hand_timeout = 0.5;  // s: a hand position older than this cannot select a target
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

struct HapticSchedulerParams {
  double period = 3.0;  // s between cues while a condition holds (thesis 3.3.3: "e.g. each 3 s")
  uint8_t intensity = 255;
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
