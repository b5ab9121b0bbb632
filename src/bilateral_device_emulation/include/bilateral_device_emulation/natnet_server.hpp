// What a NatNet server (OptiTrack Motive) sends, from the NatNet SDK's packet description (its
// PacketClient sample and NatNetClient.py read these bytes; sServerDescription / sFrameOfMocapData
// in NatNetTypes.h): server info answering NAT_CONNECT, and frames of data in stream versions 2.0
// to 4.1, with marker sets and labeled markers around the rigid bodies as Motive streams them.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace bilateral::device_side {

struct MocapRigidBody {
  int32_t id = 1;
  float x = 0, y = 0, z = 0;
  float qx = 0, qy = 0, qz = 0, qw = 1;
  bool tracked = true;
  float mean_error_m = 0.0004f;
  std::vector<float> markers;  // x y z of each marker (the body's own marker set)
};
struct MocapFrame {
  int32_t number = 0;
  double timestamp_s = 0;  // seconds since the server started
  std::vector<MocapRigidBody> bodies;
  std::vector<float> unlabeled;  // x y z of stray reflections (legacy "other" markers)
};

/// NAT_SERVERINFO (message 1) announcing the stream version.
std::vector<uint8_t> natnet_server_info(const std::string& app_name, uint8_t major, uint8_t minor);
/// NAT_FRAMEOFDATA (message 7) in the given stream version.
std::vector<uint8_t> natnet_frame(const MocapFrame& f, uint8_t major, uint8_t minor);
/// True for a packet with message ID `id` (NAT_CONNECT 0, NAT_KEEPALIVE 10, ...).
bool natnet_is_message(const uint8_t* data, std::size_t size, uint16_t id);

}  // namespace bilateral::device_side
