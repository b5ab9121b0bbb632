// OptiTrack NatNet (Motive's streaming protocol), the client side a rigid-body driver needs.
// Packets: message ID (u16), payload size (u16), payload; little-endian. Written from the NatNet
// SDK's documented packet layout as its sample clients read it (PacketClient.cpp, NatNetClient.py):
//   NAT_CONNECT (0) client -> server command port (1510)
//   NAT_SERVERINFO (1) server -> client: app name (256 bytes), app version (4), NatNet version (4)
//   NAT_FRAMEOFDATA (7) server -> client (data port 1511, or the command socket in unicast)
//   NAT_KEEPALIVE (10) client -> server: keeps a unicast subscription alive
// A frame of data, by stream version (each section's count is followed, from 4.1 on, by the
// section's size in bytes):
//   frame number (i32); marker sets (name\0, count, xyz...); legacy unlabeled markers (count,
//   xyz...); rigid bodies (id, xyz, qx qy qz qw; < 3.0: markers xyz [>= 2.0: ids, sizes];
//   >= 2.0: mean error f32; >= 2.6: params i16, bit 0 = tracking valid); >= 2.1 skeletons (id,
//   rigid bodies); >= 4.1 assets (skipped by their byte size); >= 2.3 labeled markers (id, xyz,
//   size; >= 2.6 params i16; >= 3.0 residual f32); >= 2.9 force plates and >= 2.11 devices (id,
//   channels: frame count, f32...); < 3.0: latency f32; timecode u32, subframe u32; >= 2.6:
//   timestamp (>= 2.7 double, else f32, seconds); >= 3.0: three u64 high-resolution stamps;
//   >= 4.1: precision timestamp seconds u32 + fraction u32 (4.0's suffix is 3.x's: the 4.0 SDK
//   has no precision fields); >= 2.6: frame params i16; then the end-of-data tag i32 = 0, which
//   Motive sends and every public client reads (the packet description omits it: optional here).
// The layout follows the NatNet SDK's PacketClient.cpp (UnpackFrameData, UnpackFrameSuffixData),
// read in SDK releases 2.5 to 4.1; docs/hardware.md lists the clients read and where they differ.
// Supported: 2.0 .. 4.x. A newer major version is refused by name (natnet_version_supported).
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
enum : uint16_t { kNatConnect = 0, kNatServerInfo = 1, kNatFrameOfData = 7, kNatKeepAlive = 10 };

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
  double timestamp_s = 0;      // Motive's frame time (seconds since its start), from 2.6 on
  bool has_timestamp = false;  // streams before 2.6 carry none
};

/// The message ID of a packet (first two bytes), or -1 when it is shorter than a header.
int natnet_message_id(const uint8_t* data, std::size_t size);
std::vector<uint8_t> encode_connect();
std::vector<uint8_t> encode_keepalive();
/// The NatNet version from a NAT_SERVERINFO packet.
std::optional<NatNetVersion> parse_server_info(const uint8_t* data, std::size_t size, std::string* error);
/// "" when the driver can parse frames of this stream version, else why not (names the version
/// and what is supported).
std::string natnet_version_supported(NatNetVersion v);
/// A NAT_FRAMEOFDATA packet in the given stream version, parsed to its end (the timestamp is in
/// the suffix); nullopt with the reason for anything truncated, inconsistent or non-finite.
std::optional<NatNetFrame> parse_frame(const uint8_t* data, std::size_t size, NatNetVersion v, std::string* error);

}  // namespace bilateral::protocols
