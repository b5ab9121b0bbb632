// The XSens MVN real-time network stream ("MVN real-time network streaming protocol
// specification", Xsens document MV0305P), UDP, big-endian. Every datagram: a 24-byte header --
// ID "MXTP" + a two-digit message type, sample counter (u32), datagram counter (u8: index of the
// datagram within the sample, bit 7 set on the sample's last datagram), item count (u8), time
// code (u32, ms), character ID (u8), body segment count, prop count, finger-segment count (u8
// each), 2 reserved bytes, payload size (u16) -- then the payload.
// Pose types converted here (positions in the stream's unit, the spec says cm; the driver scales):
//   01 Euler:      segment ID (i32), position x y z, rotation x y z (degrees)  28 B, Y-up
//   02 quaternion: segment ID (i32), position x y z, quaternion re i j k       32 B, Z-up
//   03 points:     point ID (i32) = 256 * segment ID + local point ID, x y z    16 B, Y-up
// Every item comes out in MVN's Z-up right-handed frame. The spec names Y-up but not the axis
// order; the Y-up frame is taken as the cyclic permutation (x_yup, y_yup, z_yup) = (y, z, x) of
// Z-up (a proper rotation, the up axis exact; any remaining turn about the up axis is what the
// driver's --yaw calibration absorbs). Type 01's Euler angles are taken as rotations about the
// fixed x, then y, then z axes (MotionBuilder's default XYZ order).
// Documented types that are not a pose (04 deprecated, 05 Unity3D relative pose, 10/11
// deprecated, 12 meta data, 13 scaling, 20 joint angles, 21/22 segment kinematics, 23 tracker
// kinematics, 24 centre of mass, 25 time code) are recognised and skipped as not used.
// Pure functions and a reassembly buffer: no sockets, no clock.
#pragma once
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace bilateral::protocols {

inline constexpr uint16_t kMvnDefaultPort = 9763;      // MVN's default; the thesis used 25114
inline constexpr int32_t kMvnRightHand = 11;           // segment ID (index 10 + 1) in the 23-segment model
inline constexpr std::size_t kMvnMaxDatagram = 65507;  // the largest UDP/IPv4 payload

struct MvnItem {
  int32_t id = 0;             // segment ID, or point ID for type 03
  float x = 0, y = 0, z = 0;  // Z-up
  bool has_orientation = false;
  float qw = 1, qx = 0, qy = 0, qz = 0;  // Z-up
};
struct MvnDatagram {
  int type = 0;
  bool pose = false;  // false: a documented datagram type this driver does not use
  uint32_t sample = 0;
  uint8_t datagram_index = 0;
  bool last_of_sample = true;
  uint8_t character = 0;
  uint32_t time_ms = 0;
  std::vector<MvnItem> items;  // pose types only
};

std::optional<MvnDatagram> parse_mvn(const uint8_t* data, std::size_t size, std::string* error);

/// Collects the datagrams of samples split over several datagrams (spec 2.4.1.3) per character
/// and type, and hands out each sample once all its parts 0..last arrived. A part of a newer
/// sample abandons the incomplete older one (counted).
class MvnSampleAssembler {
 public:
  struct Sample {
    int type = 0;
    uint8_t character = 0;
    uint32_t sample = 0;
    uint32_t time_ms = 0;
    std::vector<MvnItem> items;
  };
  std::optional<Sample> add(const MvnDatagram& d);
  uint64_t incomplete() const { return incomplete_; }

 private:
  struct Pending {
    uint32_t sample = 0;
    uint32_t time_ms = 0;
    int last_index = -1;
    std::map<uint8_t, std::vector<MvnItem>> parts;
  };
  std::map<std::pair<uint8_t, int>, Pending> pending_;
  uint64_t incomplete_ = 0;
};

}  // namespace bilateral::protocols
