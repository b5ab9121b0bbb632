// path_generator's behaviour (paper III): /uav/target + /uav/state (+ /uav/safety_distance in
// the "influenced" mode) -> /uav/path; the map on /map at start(). A target outside the map or
// within the hard clearance of an obstacle is rejected where it enters (TARGET_REJECTED, the
// previous path kept); an unreachable one is redefined (TARGET_UNREACHABLE_REDEFINED). A target
// that arrives before the first state waits for it. In the influenced mode every accepted change
// of r_s re-plans (Fig. 7 left); an r_s outside [r_i, r_o] is ignored (the executor refuses
// and reports it).
#pragma once
#include <memory>
#include <optional>

#include "bilateral_app/params.hpp"
#include "bilateral_app/scenario.hpp"
#include "bilateral_core/astar.hpp"
#include "bilateral_nodes/node_io.hpp"
#include "bilateral_nodes/ports.hpp"

namespace bilateral::nodes {

class PathGeneratorNode {
 public:
  static constexpr const char* kName = "path_generator";
  /// Its ports, the only place they are written (bilateral_nodes/ports.hpp).
  template <class B>
  static void declare_ports(B& b) {
    b.output(topics::kMap, &Outputs::map);
    b.output(topics::kPath, &Outputs::path);
    b.output(topics::kWarning, &Outputs::warning);
    b.startup(&PathGeneratorNode::start);
    b.input(topics::kState, &PathGeneratorNode::on_state);
    b.input(topics::kTarget, &PathGeneratorNode::on_target);
    b.input(topics::kSafetyDistance, &PathGeneratorNode::on_safety_distance);
  }
  struct Outputs {
    Output<nav_msgs::msg::OccupancyGrid> map;
    Output<nav_msgs::msg::Path> path;
    Output<bilateral_msgs::msg::Warning> warning;
  };
  PathGeneratorNode(const app::Scenario& sc, const app::PlannerConfig& cfg, Outputs out, Stamper stamp);

  void start(double t);  // publishes the map
  void on_state(const nav_msgs::msg::Odometry& o, double t);
  void on_target(const geometry_msgs::msg::PointStamped& target, double t);
  void on_safety_distance(const bilateral_msgs::msg::SafetyDistance& r, double t);

  int plans() const { return plans_; }
  int replans_on_r_s() const { return replans_on_r_s_; }
  int rejected_targets() const { return rejected_; }
  double r_s() const { return r_s_; }
  const core::WeightGrid& grid() const { return *grid_; }

 private:
  void rebuild();
  void plan(double t);
  void warn(uint8_t code, bool active, const core::Vec2& where, const std::string& text, double t);
  /// The current target reachable from the current state at r_s = r_i (influenced mode).
  bool reachable_at_r_i();
  const app::Scenario& sc_;
  const app::PlannerConfig cfg_;
  Outputs out_;
  Stamper stamp_;
  std::optional<core::Vec2> state_, target_;
  double r_s_;
  bool pending_ = false;
  std::unique_ptr<core::WeightGrid> grid_;
  std::unique_ptr<core::AStarPlanner> planner_;
  std::unique_ptr<core::WeightGrid> grid_at_r_i_;  // built on the first redefinition (influenced mode)
  std::unique_ptr<core::AStarPlanner> planner_at_r_i_;
  bool help_active_ = false;  // asking for a lower r_s
  int plans_ = 0, replans_on_r_s_ = 0, rejected_ = 0;
};

}  // namespace bilateral::nodes
