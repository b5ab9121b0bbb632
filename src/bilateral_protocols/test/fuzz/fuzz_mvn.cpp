// libFuzzer target: the MVN datagram parser must never crash or read past the datagram.
#include <cstddef>
#include <cstdint>

#include "bilateral_protocols/mvn.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string why;
  static bilateral::protocols::MvnSampleAssembler assembler;  // reassembly across inputs too
  if (const auto d = bilateral::protocols::parse_mvn(data, size, &why)) assembler.add(*d);
  return 0;
}
