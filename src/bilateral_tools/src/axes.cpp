#include "bilateral_plots/axes.hpp"

#include <cmath>
#include <cstdio>

namespace bilateral::plots {

std::string Ticks::label(double v) const {
  int decimals = 0;
  for (double s = step; decimals < 6 && std::abs(s - std::round(s)) > 1e-9 * std::max(1.0, std::abs(s)); s *= 10) {
    ++decimals;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(v) < 1e-12 ? 0.0 : v);
  return buf;
}

Ticks nice_ticks(double lo, double hi, int max_ticks) {
  if (!(hi > lo)) {
    lo -= 0.5;
    hi += 0.5;
  }
  if (max_ticks < 1) max_ticks = 1;
  const double raw = (hi - lo) / max_ticks;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10 * mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (m * mag >= raw * (1 - 1e-9)) {
      step = m * mag;
      break;
    }
  }
  Ticks t;
  t.step = step;
  t.lo = std::floor(lo / step + 1e-9) * step;
  t.hi = std::ceil(hi / step - 1e-9) * step;
  for (int k = 0; t.lo + k * step <= t.hi + step * 1e-6; ++k) t.values.push_back(t.lo + k * step);
  return t;
}

}  // namespace bilateral::plots
