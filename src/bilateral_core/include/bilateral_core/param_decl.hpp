// One declaration per parameter of the core: its key, default, range, unit and meaning, written
// next to the struct that carries it. The struct's default member initialiser, the core's range
// check (validate()) and the components' parameter tables (their files, --param, --help, the
// ROS 2 parameter services and the generated docs) all read this declaration, so a default or a
// range exists once. Checks that relate two parameters (beta <= 99 - alpha, r_o > r_i) stay in
// validate(): they are not ranges of one value.
#pragma once
#include <limits>
#include <string>

namespace bilateral::core {

inline constexpr double kUnbounded = std::numeric_limits<double>::infinity();

/// A real (or, with integer = true, an integral) parameter: value in [min, max], or (min, max]
/// when min_open.
struct ParamDecl {
  const char* key;
  double default_value;
  double min;
  double max;
  bool min_open;
  const char* unit;
  const char* description;
  bool integer = false;

  constexpr bool accepts(double v) const { return (min_open ? v > min : v >= min) && v <= max; }
  /// "" when v is inside the range; else "must be in (0, 10], got 50".
  std::string violation(double v) const;
};

/// A boolean parameter: no range.
struct FlagDecl {
  const char* key;
  bool default_value;
  const char* description;
};

/// A word (an address, a path, a mode): choices "" for any, else the allowed values separated
/// by '|' ("z|y").
struct TextDecl {
  const char* key;
  const char* default_value;
  const char* choices;
  const char* description;
};

constexpr ParamDecl positive_param(const char* key, double def, double max, const char* unit, const char* what) {
  return ParamDecl{key, def, 0.0, max, true, unit, what};
}
constexpr ParamDecl real_param(const char* key, double def, double min, double max, const char* unit,
                               const char* what) {
  return ParamDecl{key, def, min, max, false, unit, what};
}
constexpr ParamDecl integer_param(const char* key, int def, int min, int max, const char* what) {
  return ParamDecl{key, static_cast<double>(def), static_cast<double>(min), static_cast<double>(max), false, "", what,
                   true};
}

/// Throws ParameterError(decl.key, ...) unless value is inside the declared range.
void require(const ParamDecl& decl, double value);

}  // namespace bilateral::core
