// What the simulated operator's worn devices send: the XSens suit streams every segment of the
// body with the right hand where the operator points, and the Myo streamer answers each
// GET DATA with the pose and arm roll held now. operator_sim --devices serves them over UDP
// (the sockets stay in its shell), so xsens_driver and myo_driver read exactly what they read
// from the real suit and armband.
#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "bilateral_device_emulation/mvn_streamer.hpp"

namespace bilateral::device_side {

class OperatorWearables {
 public:
  /// MVN's 23-segment body model: the right hand is segment 11 (index 10 + 1).
  static constexpr int32_t kRightHandSegment = 11;

  explicit OperatorWearables(MvnStreamSettings settings = {}) : settings_(settings) {}

  /// The suit's next sample: all 23 segments 1 m up, the right hand at (x, y, 1.2) in the MVN
  /// frame (the map frame under xsens_driver's default transform), as its datagrams.
  std::vector<std::vector<uint8_t>> suit_sample(double hand_x, double hand_y, uint32_t time_ms);

  /// The Myo streamer's reply to a datagram: for a GET DATA, the held pose (the MyoState pose
  /// number: 0 rest, 1 fist, 2 waveIn, 3 waveOut, 4 fingersSpread, 5 doubleTap, else unknown)
  /// and roll (the streamer's 0..18 scale); nothing for any other datagram.
  static std::optional<std::vector<uint8_t>> myo_reply(const uint8_t* data, std::size_t size, uint8_t pose, int roll);

  int32_t samples_sent() const { return sample_; }

 private:
  MvnStreamSettings settings_;
  int32_t sample_ = 0;
};

}  // namespace bilateral::device_side
