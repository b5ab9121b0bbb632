// The thesis's Myo streamer protocol (appendix D): UDP; the client sends the 8 bytes
// "GET DATA"; the streamer answers with one 100-byte datagram holding, NUL-padded,
//   "<pose> ; <arm> ; <unlocked> ; <roll> ; <pitch> ; <yaw>"
// pose: rest, fist, waveIn, waveOut, fingersSpread, doubleTap, unknown, or "Not on arm";
// arm: "Left Arm", "Right Arm", "None"; unlocked: "Unlocked", "Locked", "Nothing";
// roll/pitch/yaw: integers 0..18 (the orientation quantised by the streamer).
// Pure functions: no sockets, no clock.
#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace bilateral::protocols {

inline constexpr char kMyoRequest[] = "GET DATA";
inline constexpr std::size_t kMyoReplySize = 100;
inline constexpr uint16_t kMyoDefaultPort = 5000;

struct MyoSample {
  uint8_t pose = 0;     // bilateral_msgs Gesture_Constants: REST 0 ... DOUBLE_TAP 5, UNKNOWN 255
  bool on_arm = false;  // false for "Not on arm" (pose then UNKNOWN); "unknown" on the arm is on_arm
  uint8_t arm = 0;      // MyoState_Constants: ARM_UNKNOWN 0, ARM_RIGHT 1, ARM_LEFT 2
  bool unlocked = false;
  uint8_t roll = 0, pitch = 0, yaw = 0;  // 0..18
};

/// Parses one reply datagram; nullopt with the reason in *error for anything malformed (wrong
/// size, no terminator, wrong field count, unknown names, angles outside 0..18).
std::optional<MyoSample> parse_myo_reply(const uint8_t* data, std::size_t size, std::string* error);

}  // namespace bilateral::protocols
