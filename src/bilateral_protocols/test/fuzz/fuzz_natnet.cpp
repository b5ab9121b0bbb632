// libFuzzer target: the NatNet frame parser (every supported layout) must never crash or over-read.
#include <cstddef>
#include <cstdint>

#include "bilateral_protocols/natnet.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string why;
  bilateral::protocols::parse_frame(data, size, {3, 0}, &why);
  bilateral::protocols::parse_frame(data, size, {2, 6}, &why);
  bilateral::protocols::parse_frame(data, size, {2, 0}, &why);
  bilateral::protocols::parse_frame(data, size, {4, 0}, &why);
  bilateral::protocols::parse_frame(data, size, {4, 1}, &why);
  bilateral::protocols::parse_server_info(data, size, &why);
  return 0;
}
