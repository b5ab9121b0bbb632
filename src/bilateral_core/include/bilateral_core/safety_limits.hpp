// Safety-relevant limits, checked where a value enters the core, once: the safety distance r_s
// must be finite and within [r_i, r_o] (thesis V: the operator chooses only between these).
// A value outside is refused, never clamped: clamping would obey a request nobody made.
#pragma once
#include <string>

#include "bilateral_core/param_decl.hpp"

namespace bilateral::core {

// The experiment's safety facts (a scenario's safety_distance section and uav_radius): the
// defaults of the thesis's experiment, every struct that carries r_i, r_o or the radius reads
// them here.
namespace experiment_decl {
inline constexpr ParamDecl r_i =
    positive_param("r_i", 0.31, 10, "m", "lowest safety distance the operator may choose (thesis V)");
inline constexpr ParamDecl r_o = positive_param("r_o", 0.62, 10, "m", "highest safety distance; above r_i");
inline constexpr ParamDecl levels =
    integer_param("levels", 12, 2, 255, "r_s levels in [r_i, r_o] (the Myo's quantised roll, paper VII-B)");
inline constexpr ParamDecl uav_radius =
    positive_param("uav_radius", 0.26, 5, "m", "AR.Drone 2.0 with its indoor hull: 0.52 m across; below r_i");
// r_i must leave the UAV's body a gap to the walls at least as large as its position error under
// the modelled disturbance: the largest incursion inside r_s measured in Monte Carlo at the
// default intensity is 0.05 m (docs/components.md, "Scenarios").
inline constexpr ParamDecl min_clearance =
    real_param("min_clearance", 0.05, 0, 1, "m",
               "the least gap r_i leaves between the UAV's body and a wall (r_i >= uav_radius + this)");
}  // namespace experiment_decl

struct RsLimits {
  double r_i = experiment_decl::r_i.default_value;  // lowest assignable safety distance, metres
  double r_o = experiment_decl::r_o.default_value;  // highest, metres
  /// "" when r_s may be used; otherwise why not (for the warning).
  std::string violation(double r_s) const;
  bool accepts(double r_s) const { return violation(r_s).empty(); }
};

}  // namespace bilateral::core
