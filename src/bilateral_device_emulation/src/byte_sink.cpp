#include "bilateral_device_emulation/byte_sink.hpp"

#include <cstring>

namespace bilateral::device_side {

void ByteSink::put(uint64_t v, int width) {
  for (int k = 0; k < width; ++k) {
    const int shift = order_ == Order::Little ? 8 * k : 8 * (width - 1 - k);
    bytes_.push_back(static_cast<uint8_t>(v >> shift));
  }
}

void ByteSink::patch(std::size_t at, uint64_t v, int width) {
  for (int k = 0; k < width; ++k) {
    const int shift = order_ == Order::Little ? 8 * k : 8 * (width - 1 - k);
    bytes_.at(at + static_cast<std::size_t>(k)) = static_cast<uint8_t>(v >> shift);
  }
}

void ByteSink::f32(float v) {
  uint32_t bits;
  std::memcpy(&bits, &v, 4);
  put(bits, 4);
}

void ByteSink::f64(double v) {
  uint64_t bits;
  std::memcpy(&bits, &v, 8);
  put(bits, 8);
}

}  // namespace bilateral::device_side
