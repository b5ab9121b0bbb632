// The XSens MVN real-time network stream (MVN Studio "network streamer"), UDP, big-endian:
// a 24-byte header -- ID "MXTP" + a two-digit message type ("01" Euler, "02" quaternion,
// "03" point positions), sample counter (int32), datagram counter (uint8, bit 7 = last of the
// sample), item count (uint8), time code (uint32 ms), character ID (uint8), body segment count,
// prop count, finger-segment count (uint8 each), reserved (2 bytes), payload size (uint16) --
// then one record per item:
//   01: segment ID (int32), position x y z (float32), rotation x y z (float32, degrees)   28 B
//   02: segment ID (int32), position x y z (float32), quaternion w x y z (float32)        32 B
//   03: point ID (int32), position x y z (float32)                                          16 B
// Pure functions: no sockets, no clock.
#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace bilateral::protocols {

inline constexpr uint16_t kMvnDefaultPort = 9763;  // MVN's default; the thesis used 25114
inline constexpr int32_t kMvnRightHand = 11;       // segment ID in the 23-segment body model

struct MvnItem {
  int32_t id = 0;
  float x = 0, y = 0, z = 0;
};
struct MvnDatagram {
  int type = 0;  // 1, 2 or 3
  int32_t sample = 0;
  uint32_t time_ms = 0;
  std::vector<MvnItem> items;  // positions; orientations are parsed but not kept
};

std::optional<MvnDatagram> parse_mvn(const uint8_t* data, std::size_t size, std::string* error);
std::vector<uint8_t> encode_mvn_quaternion(int32_t sample, uint32_t time_ms, const std::vector<MvnItem>& segments);

}  // namespace bilateral::protocols
