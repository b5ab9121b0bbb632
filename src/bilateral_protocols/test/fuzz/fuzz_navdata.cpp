// libFuzzer target: the navdata parser and the AT command parser (the emulator's input) must
// never crash or read past the datagram.
#include <cstddef>
#include <cstdint>

#include "bilateral_protocols/ardrone.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string why;
  bilateral::protocols::parse_navdata(data, size, &why);
  std::size_t errors = 0;
  bilateral::protocols::parse_at(data, size, &errors);
  return 0;
}
