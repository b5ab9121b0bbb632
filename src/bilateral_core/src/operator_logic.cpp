#include "bilateral_core/operator_logic.hpp"

#include "bilateral_core/codes.hpp"

#include <algorithm>
#include <cmath>

#include "bilateral_core/errors.hpp"

namespace bilateral::core {

void ParameterHandlerParams::validate() const {
  require(experiment_decl::r_i, r_i);
  require(experiment_decl::r_o, r_o);
  if (!(r_o > r_i)) throw ParameterError("r_o", "must be greater than r_i");
  require(experiment_decl::levels, levels);
  require(handler_decl::initial_level, initial_level);
  if (initial_level > levels - 1) throw ParameterError("initial_level", "must be -1 or below the number of levels");
  require(handler_decl::roll_steps_per_level, roll_steps_per_level);
}

ParameterHandler::ParameterHandler(ParameterHandlerParams p) : p_(p) {
  p_.validate();
  level_ = p_.initial_level < 0 ? p_.levels - 1 : p_.initial_level;
}

double ParameterHandler::r_s_of(int level) const {
  return p_.r_i + (p_.r_o - p_.r_i) * static_cast<double>(level) / (p_.levels - 1);
}
double ParameterHandler::r_s() const { return r_s_of(level_); }

bool ParameterHandler::set_level(int level) {
  const int l = std::clamp(level, 0, p_.levels - 1);
  const bool changed = l != level_;
  level_ = l;
  return changed;
}

bool ParameterHandler::step(int delta) { return set_level(level_ + delta); }

bool ParameterHandler::on_myo(Pose pose, int roll) {
  roll = std::clamp(roll, 0, 18);
  bool changed = false;
  if (pose == Pose::Fist && !adjusting_) {
    adjusting_ = true;
    roll0_ = roll;
    level0_ = level_;
  } else if (pose != Pose::Fist && adjusting_) {
    adjusting_ = false;
  }
  if (adjusting_) {
    const int steps = (roll - roll0_) / p_.roll_steps_per_level;
    changed = set_level(level0_ + (p_.invert_roll ? steps : -steps));
  }
  if (pose != last_pose_) {
    // Discrete one-level steps (also the GUI's keyboard fallback, sent as these gestures).
    if (pose == Pose::WaveIn) changed = step(-1) || changed;
    if (pose == Pose::WaveOut) changed = step(+1) || changed;
  }
  last_pose_ = pose;
  return changed;
}

void TaskManagerParams::validate() const { require(task_decl::hand_timeout, hand_timeout); }

TaskManager::TaskManager(TaskManagerParams p) : p_(p) { p_.validate(); }

void TaskManager::on_hand(const Vec2& position_map, double t) {
  hand_ = position_map;
  hand_t_ = t;
}

std::optional<Vec2> TaskManager::on_gesture(Pose pose, double t) {
  if (pose != Pose::FingersSpread || !hand_ || t - hand_t_ > p_.hand_timeout) return std::nullopt;
  target_ = *hand_;
  return target_;
}

std::optional<Vec2> TaskManager::on_click(const Vec2& position_map, double) {
  if (!position_map.allFinite()) return std::nullopt;
  target_ = position_map;
  return target_;
}

void HapticSchedulerParams::validate() const {
  require(haptic_decl::period, period);
  require(haptic_decl::intensity, intensity);
}

HapticScheduler::HapticScheduler(HapticSchedulerParams p) : p_(p) { p_.validate(); }

// A help request is the travelling wave (thesis pattern 2); every other condition the pulse.
uint8_t HapticScheduler::pattern_for(uint8_t warning) {
  return warning == code(WarningCode::HelpRequestedBlocked) ? code(HapticPattern::Wave) : code(HapticPattern::Pulse);
}

void HapticScheduler::on_warning(uint8_t code, bool active, double t) {
  if (!active) {
    next_cue_.erase(code);
    return;
  }
  next_cue_.emplace(code, t);  // keeps an existing schedule: no extra cue for a repeat
}

std::vector<HapticCueOut> HapticScheduler::tick(double t) {
  std::vector<HapticCueOut> out;
  for (auto& [code, next] : next_cue_) {
    if (t + 1e-9 >= next) {
      out.push_back({pattern_for(code), p_.intensity, code, t});
      next += p_.period * std::max(1.0, std::floor((t - next) / p_.period) + 1.0);
    }
  }
  return out;
}

bool HapticScheduler::any_active() const { return !next_cue_.empty(); }

}  // namespace bilateral::core
