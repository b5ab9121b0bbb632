#include "bilateral_device_emulation/operator_wearables.hpp"

#include "bilateral_device_emulation/myo_streamer_device.hpp"

namespace bilateral::device_side {

std::vector<std::vector<uint8_t>> OperatorWearables::suit_sample(double hand_x, double hand_y, uint32_t time_ms) {
  std::vector<MvnSegmentPose> segs = standing_person(hand_x, hand_y + 0.25);  // the operator by the hand
  MvnSegmentPose& hand = segs[kRightHandSegment - 1];
  hand.x = hand_x;
  hand.y = hand_y;
  hand.z = 1.2;
  return mvn_pose_datagrams(settings_, static_cast<uint32_t>(++sample_), time_ms, segs);
}

std::optional<std::vector<uint8_t>> OperatorWearables::myo_reply(const uint8_t* data, std::size_t size, uint8_t pose,
                                                                 int roll) {
  if (!is_get_data(data, size)) return std::nullopt;
  static const char* const kPoseNames[] = {"rest", "fist", "waveIn", "waveOut", "fingersSpread", "doubleTap"};
  MyoReading r;
  r.pose = pose < 6 ? kPoseNames[pose] : "unknown";
  r.roll = roll;
  return myo_streamer_reply(r);
}

}  // namespace bilateral::device_side
