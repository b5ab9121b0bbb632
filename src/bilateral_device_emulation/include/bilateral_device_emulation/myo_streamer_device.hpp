// The thesis's Myo streamer (its appendix D) as the armband's PC runs it: it answers each UDP
// "GET DATA" with one 100-byte datagram of NUL-padded text
// "<pose> ; <arm> ; <lock> ; <roll> ; <pitch> ; <yaw>".
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace bilateral::device_side {

struct MyoReading {
  std::string pose = "rest";         // rest, fist, waveIn, waveOut, fingersSpread, doubleTap, unknown, Not on arm
  std::string arm = "Right Arm";     // Right Arm, Left Arm, None
  std::string lock = "Unlocked";     // Unlocked, Locked, Nothing
  int roll = 9, pitch = 9, yaw = 9;  // 0..18
};

std::vector<uint8_t> myo_streamer_reply(const MyoReading& r);
bool is_get_data(const uint8_t* data, std::size_t size);

}  // namespace bilateral::device_side
