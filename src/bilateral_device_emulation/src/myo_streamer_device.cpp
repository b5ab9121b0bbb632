#include "bilateral_device_emulation/myo_streamer_device.hpp"

#include <cstring>

namespace bilateral::device_side {

std::vector<uint8_t> myo_streamer_reply(const MyoReading& r) {
  const std::string text = r.pose + " ; " + r.arm + " ; " + r.lock + " ; " + std::to_string(r.roll) + " ; " +
                           std::to_string(r.pitch) + " ; " + std::to_string(r.yaw);
  std::vector<uint8_t> reply(100, 0);
  std::memcpy(reply.data(), text.data(), std::min<std::size_t>(text.size(), 99));
  return reply;
}

bool is_get_data(const uint8_t* data, std::size_t size) { return size >= 8 && std::memcmp(data, "GET DATA", 8) == 0; }

}  // namespace bilateral::device_side
