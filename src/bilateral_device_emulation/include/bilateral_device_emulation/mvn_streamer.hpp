// What MVN's network streamer sends ("MVN real-time network streaming protocol specification",
// Xsens MV0305P): pose datagrams of types 01 (Euler, Y-up), 02 (quaternion, Z-up) and 03
// (point positions, Y-up), split over several datagrams when a sample exceeds the size limit
// (datagram counter 0, 1, ... with bit 7 on the last), and the non-pose types 12 (meta data)
// and 25 (time code) a streamer may interleave.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace bilateral::device_side {

/// One segment of the body, in MVN's Z-up right-handed frame (the sender converts to Y-up
/// for types 01 and 03 as the specification prescribes).
struct MvnSegmentPose {
  int32_t segment_id = 0;      // 1..23 body, 24..27 props, then finger segments
  double x = 0, y = 0, z = 0;  // position, m (written in m in type 02, in cm in 01 and 03, as MVN Studio does)
  double qw = 1, qx = 0, qy = 0, qz = 0;
};

/// The 23 body segments of a person standing at (x, y) on the floor, in MVN's segment order
/// (pelvis, spine, neck, head, right arm, left arm, right leg, left leg), 1.7 m tall: what
/// MVN Studio streams of a suit, so that a driver's plausibility checks see a body.
std::vector<MvnSegmentPose> standing_person(double x = 0, double y = 0);

struct MvnStreamSettings {
  int message_type = 2;  // 1, 2 or 3
  uint8_t character = 0;
  uint8_t body_segments = 23, props = 0, finger_segments = 0;
  std::size_t max_datagram_bytes = 1500;  // split above this (MVN keeps to the MTU)
};

/// The datagrams of one sample.
std::vector<std::vector<uint8_t>> mvn_pose_datagrams(const MvnStreamSettings& s, uint32_t sample, uint32_t time_ms,
                                                     const std::vector<MvnSegmentPose>& segments);
/// Type 12: "name:<name>\nxmid:<id>\n" (strings preceded by their length, spec 2.5.12).
std::vector<uint8_t> mvn_meta_datagram(uint8_t character, uint32_t sample, const std::string& name);
/// Type 25: the 12-character time code "HH:MM:SS.mmm".
std::vector<uint8_t> mvn_time_code_datagram(uint8_t character, uint32_t sample, uint32_t time_ms);

}  // namespace bilateral::device_side
