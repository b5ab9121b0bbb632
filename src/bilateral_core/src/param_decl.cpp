#include "bilateral_core/param_decl.hpp"

#include <cmath>
#include <sstream>

#include "bilateral_core/errors.hpp"

namespace bilateral::core {

std::string ParamDecl::violation(double v) const {
  if (std::isfinite(v) && accepts(v) && (!integer || v == std::floor(v))) return "";
  std::ostringstream os;
  if (integer && std::isfinite(v) && v != std::floor(v)) {
    os << "must be an integer, got " << v;
  } else {
    os << "must be in " << (min_open ? "(" : "[") << min << ", " << max << "]";
    if (*unit) os << ' ' << unit;
    os << ", got " << v;
  }
  return os.str();
}

void require(const ParamDecl& decl, double value) {
  const std::string why = decl.violation(value);
  if (!why.empty()) throw ParameterError(decl.key, why);
}

}  // namespace bilateral::core
