#include "bilateral_core/safety_limits.hpp"

#include <cmath>
#include <cstdio>

namespace bilateral::core {

std::string RsLimits::violation(double r_s) const {
  if (!std::isfinite(r_s)) return "r_s is not a finite number";
  if (r_s < r_i - 1e-9 || r_s > r_o + 1e-9) {
    char buf[120];
    std::snprintf(buf, sizeof buf, "r_s = %.3f m is outside [r_i, r_o] = [%.3f, %.3f] m", r_s, r_i, r_o);
    return buf;
  }
  return "";
}

}  // namespace bilateral::core
