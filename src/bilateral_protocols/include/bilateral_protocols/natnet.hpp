// OptiTrack NatNet (Motive's streaming protocol), the parts a rigid-body client needs.
// Packets: message ID (u16), payload size (u16), payload; little-endian.
//   NAT_CONNECT (0) client -> server command port (1510): "hello" payload
//   NAT_SERVERINFO (1) server -> client: app name (256 bytes), app version (4 bytes), NatNet
//     version (4 bytes) [3.x: + clock frequency u64, data port u16, multicast flag u8, group[4]]
//   NAT_FRAMEOFDATA (7) server -> client data port (1511): frame number (i32), marker sets
//     (count; each: name\0, marker count, x y z floats), legacy unlabeled markers (count, x y z),
//     rigid bodies (count; each: id i32, x y z, qx qy qz qw; NatNet < 3: marker count, positions
//     [>= 2.0: + marker ids, sizes]; >= 2.0: mean error float; >= 2.6: params i16, bit 0 =
//     tracking valid), then skeletons, labeled markers, ... (not needed here).
// Pure functions: no sockets, no clock.
#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace bilateral::protocols {

inline constexpr uint16_t kNatNetCommandPort = 1510;
inline constexpr uint16_t kNatNetDataPort = 1511;
enum : uint16_t { kNatConnect = 0, kNatServerInfo = 1, kNatFrameOfData = 7 };

struct NatNetVersion {
  uint8_t major = 3, minor = 0;
};
struct NatNetRigidBody {
  int32_t id = 0;
  float x = 0, y = 0, z = 0;
  float qx = 0, qy = 0, qz = 0, qw = 1;
  bool tracking_valid = true;
};
struct NatNetFrame {
  int32_t frame = 0;
  std::vector<NatNetRigidBody> bodies;
};

std::vector<uint8_t> encode_connect();
std::vector<uint8_t> encode_server_info(const std::string& app, NatNetVersion v);
/// The NatNet version from a NAT_SERVERINFO packet.
std::optional<NatNetVersion> parse_server_info(const uint8_t* data, std::size_t size, std::string* error);
std::vector<uint8_t> encode_frame(const NatNetFrame& f, NatNetVersion v);
/// A NAT_FRAMEOFDATA packet in the given stream version; nullopt with the reason for anything
/// truncated, inconsistent or non-finite.
std::optional<NatNetFrame> parse_frame(const uint8_t* data, std::size_t size, NatNetVersion v, std::string* error);

}  // namespace bilateral::protocols
