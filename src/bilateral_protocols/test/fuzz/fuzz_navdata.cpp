// libFuzzer target: the navdata parser must never crash or read past the datagram.
#include <cstddef>
#include <cstdint>

#include "bilateral_protocols/ardrone.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string why;
  bilateral::protocols::parse_navdata(data, size, &why);
  return 0;
}
