// Axis ticks for the figures: "nice" steps (1, 2, 2.5 or 5 x 10^k) covering a data range, as
// people draw axes by hand, instead of the range divided into equal parts (2.53, 1.96, ...).
#pragma once
#include <string>
#include <vector>

namespace bilateral::plots {

struct Ticks {
  double lo = 0, hi = 1, step = 1;  // the axis runs from lo to hi (multiples of step)
  std::vector<double> values;       // lo, lo + step, ..., hi
  /// A tick's label with as many decimals as the step needs ("0.5", "2", "0.25").
  std::string label(double v) const;
};

/// Ticks for [lo, hi] with at most max_ticks intervals; the axis is widened to whole steps.
/// A degenerate range (lo == hi) is widened by 0.5 on both sides first.
Ticks nice_ticks(double lo, double hi, int max_ticks = 6);

}  // namespace bilateral::plots
