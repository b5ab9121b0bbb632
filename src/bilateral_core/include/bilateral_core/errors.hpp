// Errors of the core: a parameter outside its range names the parameter, its value and the range.
#pragma once
#include <sstream>
#include <stdexcept>
#include <limits>
#include <string>

namespace bilateral::core {

class ParameterError : public std::invalid_argument {
 public:
  ParameterError(const std::string& parameter, const std::string& reason)
      : std::invalid_argument(parameter + ": " + reason), parameter_(parameter), reason_(reason) {}
  const std::string& parameter() const { return parameter_; }
  /// Why, without the parameter's name.
  const std::string& reason() const { return reason_; }

 private:
  std::string parameter_;
  std::string reason_;
};

/// Throws ParameterError unless lo <= value <= hi (and value is finite).
inline void require_range(const std::string& name, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi)) {
    std::ostringstream os;
    os << "value " << value << " is outside [" << lo << ", " << hi << "]";
    throw ParameterError(name, os.str());
  }
}
inline void require_positive(const std::string& name, double value) {
  if (!(value > 0.0) || value == std::numeric_limits<double>::infinity()) {
    std::ostringstream os;
    os << "value " << value << " must be a positive finite number";
    throw ParameterError(name, os.str());
  }
}

}  // namespace bilateral::core
