// Appends integers and floats to a byte buffer in a chosen byte order (NatNet and navdata are
// little-endian, MVN is big-endian).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace bilateral::device_side {

class ByteSink {
 public:
  enum class Order { Little, Big };
  explicit ByteSink(Order order) : order_(order) {}
  void u8(uint8_t v) { bytes_.push_back(v); }
  void u16(uint16_t v) { put(v, 2); }
  void u32(uint32_t v) { put(v, 4); }
  void u64(uint64_t v) { put(v, 8); }
  void i32(int32_t v) { put(static_cast<uint32_t>(v), 4); }
  void f32(float v);
  void f64(double v);
  void text(const std::string& s) { bytes_.insert(bytes_.end(), s.begin(), s.end()); }
  void zeros(std::size_t n) { bytes_.insert(bytes_.end(), n, 0); }
  /// Overwrites 2 or 4 bytes at `at` (a size field known only once its section is written).
  void patch(std::size_t at, uint64_t v, int width);
  std::size_t size() const { return bytes_.size(); }
  const std::vector<uint8_t>& bytes() const { return bytes_; }

 private:
  void put(uint64_t v, int width);
  Order order_;
  std::vector<uint8_t> bytes_;
};

}  // namespace bilateral::device_side
