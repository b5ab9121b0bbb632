// The codes the core decides on, as plain enums: warning codes (which warning asks the operator
// for help, which the armband makes felt) and haptic patterns. Their values are the IDL's
// (bilateral_msgs Warning_Constants, HapticCue_Constants); bilateral_app checks each at
// compile time (codes_check.hpp), so the core needs no generated code.
#pragma once
#include <cstdint>

namespace bilateral::core {

enum class WarningCode : uint8_t {
  HelpRequestedBlocked = 1,
  SafetyDistanceBreached = 2,
  TargetUnreachableRedefined = 3,
  StateLost = 4,
  DeviceLost = 5,
  TargetRejected = 6,
  Collision = 7,
  TargetReached = 8,
  UnsafeValueRefused = 9,
  DeviceFault = 10,
  WayBlockedByUav = 11,
};

enum class HapticPattern : uint8_t {
  Stop = 0,
  Pulse = 1,  // thesis pattern 1: all motors 150 ms on / 50 ms off, 5 times
  Wave = 2,   // thesis pattern 2: a sine wave travelling around the arm in 1 s
};

constexpr uint8_t code(WarningCode c) { return static_cast<uint8_t>(c); }
constexpr uint8_t code(HapticPattern p) { return static_cast<uint8_t>(p); }

}  // namespace bilateral::core
