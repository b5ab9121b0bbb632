// Path executor, setpoint selection (paper IV-A): relocation of x_c onto the r_s border when
// d_obs(x_c) < r_s (Fig. 6), line of sight to the furthest path point x_p (Algorithm 1), the
// R_max limit on x_sp, target-reached and no-progress (help request) detection.
// Time is injected (seconds, any epoch); nothing here reads a clock.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "bilateral_core/obstacle_map.hpp"
#include "bilateral_core/param_decl.hpp"
#include "bilateral_core/safety_limits.hpp"

namespace bilateral::core {

// The executor's parameters (setpoint_selector's table; param_decl.hpp).
namespace selector_decl {
inline constexpr ParamDecl r_max = positive_param("r_max", 0.6, 10, "m", "R_max: largest distance x_c -> x_sp");
inline constexpr ParamDecl target_tolerance =
    positive_param("target_tolerance", 0.10, 5, "m", "the target counts as reached within this");
inline constexpr ParamDecl blocked_time =
    positive_param("blocked_time", 2.0, 600, "s", "without progress before asking for help");
inline constexpr ParamDecl progress_epsilon =
    positive_param("progress_epsilon", 0.05, 5, "m", "progress that resets the no-progress timer");
inline constexpr ParamDecl help_repeat_period =
    positive_param("help_repeat_period", 3.0, 600, "s", "between repeated help requests while blocked");
// A help request is withdrawn only once the UAV is this far through the constriction it waited
// in front of (hover drift, creeping closer as r_s is lowered step by step, or a re-plan do not
// withdraw it).
inline constexpr ParamDecl help_clear_distance =
    positive_param("help_clear_distance", 0.3, 5, "m",
                   "a help request is withdrawn once the UAV is this far through the constriction it waited at");
inline constexpr ParamDecl relocation_margin =
    real_param("relocation_margin", 0.005, 0, 0.1, "m", "x_c is relocated this far outside the r_s border");
// Not in the table: projection steps of the relocation (1 = single, 2+ = double, Fig. 6).
inline constexpr ParamDecl max_relocations =
    integer_param("max_relocations", 4, 1, 16, "projection steps of the relocation of x_c (Fig. 6)");
}  // namespace selector_decl

struct SetpointSelectorParams {
  double r_max = selector_decl::r_max.default_value;
  double target_tolerance = selector_decl::target_tolerance.default_value;
  double blocked_time = selector_decl::blocked_time.default_value;
  double progress_epsilon = selector_decl::progress_epsilon.default_value;
  double help_repeat_period = selector_decl::help_repeat_period.default_value;
  double help_clear_distance = selector_decl::help_clear_distance.default_value;
  double relocation_margin = selector_decl::relocation_margin.default_value;
  int max_relocations = static_cast<int>(selector_decl::max_relocations.default_value);
  void validate() const;
};

struct SetpointOutput {
  Vec2 x_c_measured{0, 0};  // as measured
  Vec2 x_c{0, 0};           // after relocation
  Vec2 x_p{0, 0};           // furthest path point in line of sight
  Vec2 x_sp{0, 0};          // the setpoint
  double r_s = 0.0;
  double d_obs = 0.0;  // d_obs(x_c measured)
  std::size_t path_index = 0;
  bool relocated = false;
  bool double_relocated = false;
  bool r_max_limited = false;
  bool target_reached = false;
  bool blocked = false;  // no progress: help requested
  bool hover = false;    // no path: hold the position where the UAV was when it got none
  bool breach = false;   // d_obs(x_c) < r_s
};

enum class SelectorEventType {
  HelpRequested,  // blocked (first time, and again every help_repeat_period)
  HelpCleared,    // progress again after a help request
  BreachStarted,  // d_obs(x_c) < r_s began
  BreachEnded,
  TargetReached,
};

struct SelectorEvent {
  SelectorEventType type;
  double t;
  Vec2 position;
  int repeat = 0;  // HelpRequested: 0 for the first request, then 1, 2, ...
};

class SetpointSelector {
 public:
  /// r_s: the initial safety distance; limits: the only values set_r_s accepts (ParameterError
  /// if the initial r_s is outside them).
  SetpointSelector(const ObstacleMap& map, SetpointSelectorParams params, double r_s, RsLimits limits);

  /// The map from the next update on (a fleet: the room with the other UAVs' discs); the caller
  /// keeps it alive while it is in use.
  void set_map(const ObstacleMap& map) { map_ = &map; }
  const ObstacleMap& map() const { return *map_; }
  /// A new path p(x_s, x_t) (world points, start first); an empty path means hover.
  void set_path(std::vector<Vec2> path, double t);
  /// Refuses (returns false, r_s unchanged) any value outside the limits: a foreign
  /// participant's r_s = 0.05 m never reaches the executor.
  bool set_r_s(double r_s, double t);
  /// Why the last refused r_s was refused.
  const std::string& last_refusal() const { return last_refusal_; }
  const RsLimits& limits() const { return limits_; }
  /// R_max from now on (a run-time parameter change; the caller checked it against its range).
  void set_r_max(double r_max) { p_.r_max = r_max; }
  double r_max() const { return p_.r_max; }
  double r_s() const { return r_s_; }
  bool has_path() const { return !path_.empty(); }

  /// One selection step for the measured position x_c at time t.
  SetpointOutput update(const Vec2& x_c, double t);
  /// Events raised since the last call.
  std::vector<SelectorEvent> take_events();

  /// Relocation alone (Fig. 6): returns x_c moved onto the r_s border and the step count. In a
  /// space narrower than 2 r_s (no point of the r_s border is r_s from every wall) x_c goes to
  /// the point of most clearance near it instead (most_clearance_near).
  std::pair<Vec2, int> relocate(const Vec2& x_c) const;
  /// The point of most clearance reached by climbing d_obs from `from` (away from the nearest
  /// obstacle, or along the bisector of the two nearest), at most `reach` away, inside the map.
  Vec2 most_clearance_near(const Vec2& from, double reach) const;
  /// Algorithm 1 alone: index of the furthest path point visible from x_c with clearance > r_s,
  /// or nullopt.
  std::optional<std::size_t> line_of_sight(const Vec2& x_c) const;
  /// The R_max limit: the point on x_c -> x_p at distance R_max from x_c, or x_p if closer.
  static Vec2 limit_r_max(const Vec2& x_c, const Vec2& x_p, double r_max, bool* limited = nullptr);

 private:
  void reset_progress(double t);
  /// The remaining way from the narrowest point of the stretch ahead of path index `from` that is
  /// closer to an obstacle than r_s.
  double constriction_ahead(std::size_t from) const;

  const ObstacleMap* map_;
  SetpointSelectorParams p_;
  RsLimits limits_;
  double r_s_;
  std::string last_refusal_;
  std::vector<Vec2> path_;
  std::vector<double> remaining_;  // path length from point i to the end
  double best_remaining_ = 0.0;
  double last_progress_t_ = 0.0;
  bool blocked_ = false;
  double constriction_remaining_ = 0;  // the way left from the narrowest point ahead when blocked
  int help_count_ = 0;
  double last_help_t_ = 0.0;
  bool breach_ = false;
  bool reached_ = false;
  std::optional<Vec2> hold_;  // where to hover while there is no path
  std::vector<SelectorEvent> events_;
};

}  // namespace bilateral::core
