// The driver node tests' FaultOutputs: every fault and clearing, recorded in order. Reports are
// never rate limited here (fault() answers true), so a test sees each call the node makes.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "bilateral_drivers/fault_outputs.hpp"

namespace bilateral::drivers::test {

struct FaultRecorder {
  struct Fault {
    protocols::DeviceFault fault;
    double t;
    uint64_t n;
    std::string text;
    bool cleared;
  };
  std::vector<Fault> all;

  /// Bound to this recorder: it must outlive the node that reports to it.
  FaultOutputs outputs() {
    return {[this](protocols::DeviceFault f, double t, const std::string& text, uint64_t n) {
              all.push_back({f, t, n, text, false});
              return true;
            },
            [this](protocols::DeviceFault f, const std::string& text) {
              all.push_back({f, 0, 0, text, true});
            }};
  }
  std::size_t count(protocols::DeviceFault f, bool cleared = false) const {
    std::size_t k = 0;
    for (const auto& x : all) k += (x.fault == f && x.cleared == cleared) ? 1 : 0;
    return k;
  }
};

}  // namespace bilateral::drivers::test
