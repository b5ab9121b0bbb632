// libFuzzer target: the MVN datagram parser must never crash or read past the datagram.
#include <cstddef>
#include <cstdint>

#include "bilateral_protocols/mvn.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string why;
  bilateral::protocols::parse_mvn(data, size, &why);
  return 0;
}
