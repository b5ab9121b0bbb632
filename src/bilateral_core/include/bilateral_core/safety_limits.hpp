// Safety-relevant limits, checked where a value enters the core, once: the safety distance r_s
// must be finite and within [r_i, r_o] (thesis V: the operator chooses only between these).
// A value outside is refused, never clamped: clamping would obey a request nobody made.
#pragma once
#include <string>

namespace bilateral::core {

struct RsLimits {
  double r_i = 0.31;  // lowest assignable safety distance, metres
  double r_o = 0.62;  // highest, metres
  /// "" when r_s may be used; otherwise why not (for the warning).
  std::string violation(double r_s) const;
  bool accepts(double r_s) const { return violation(r_s).empty(); }
};

}  // namespace bilateral::core
