// path_generator's behaviour (paper III): /uav/target + /uav/state (+ /uav/safety_distance in
// the "influenced" mode) -> /uav/path; the map on /map at start(). A target outside the map or
// within the hard clearance of an obstacle is rejected where it enters (TARGET_REJECTED, the
// previous path kept); an unreachable one is redefined (TARGET_UNREACHABLE_REDEFINED). A target
// that arrives before the first state waits for it. In the influenced mode every accepted change
// of r_s re-plans (Fig. 7 left); an r_s outside [r_i, r_o] is ignored (the executor refuses
// and reports it).
// A fleet: it publishes its UAV's position on /fleet/position (the one topic every UAV shares)
// and, with keep_apart, plans around the others (each a disc of its radius at its last
// position, re-planned when one moved fleet_replan_distance, at most fleet_replan_hz; a UAV
// with the right of way, app::fleet_priority, also along where it goes within fleet_lookahead,
// so the lower UAV yields to the higher one: prioritised planning; a lower UAV holding in the way
// of a higher one that holds too backs off fleet_retreat metres along where it came from). When only
// another UAV blocks the way (the map alone has a path), it holds where it is (an empty path), says so
// (WAY_BLOCKED_BY_UAV) and goes on once the way clears; a UAV it has not heard of for
// fleet_timeout is no obstacle.
#pragma once
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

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
    b.output(topics::kFleetPosition, &Outputs::fleet_position);
    b.input(topics::kFleetPosition, &PathGeneratorNode::on_fleet_position);
  }
  struct Outputs {
    Output<nav_msgs::msg::OccupancyGrid> map;
    Output<nav_msgs::msg::Path> path;
    Output<bilateral_msgs::msg::Warning> warning;
    Output<bilateral_msgs::msg::FleetPosition> fleet_position;
  };
  /// uav: this UAV's name on /fleet/position (its namespace, "/" without one).
  PathGeneratorNode(const app::Scenario& sc, const app::PlannerConfig& cfg, Outputs out, Stamper stamp,
                    std::string uav = "/");

  void start(double t);  // publishes the map
  void on_state(const nav_msgs::msg::Odometry& o, double t);
  void on_target(const geometry_msgs::msg::PointStamped& target, double t);
  void on_safety_distance(const bilateral_msgs::msg::SafetyDistance& r, double t);
  void on_fleet_position(const bilateral_msgs::msg::FleetPosition& p, double t);

  int plans() const { return plans_; }
  /// The other UAVs it plans around now.
  std::size_t uavs_kept_apart() const { return planned_around_.size(); }
  bool waiting_for_uav() const { return waiting_for_uav_; }
  bool backing_off() const { return backing_off_; }
  int replans_on_r_s() const { return replans_on_r_s_; }
  int rejected_targets() const { return rejected_; }
  double r_s() const { return r_s_; }
  const core::WeightGrid& grid() const { return *grid_; }

 private:
  void rebuild();
  void plan(double t);
  /// The fleet's moves since the last plan around them call for another (someone came, went or
  /// moved fleet_replan_distance).
  bool fleet_changed(double t);
  std::map<std::string, core::Vec2> uavs_near_way() const;
  void plan_around_fleet();
  void publish_path(const std::vector<core::Vec2>& points, double t);
  /// Holding in the way of a higher UAV that holds too (each waiting for the other): back off
  /// along the way it came, so the higher one can pass.
  void back_off_if_deadlocked(double t);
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
  // The fleet.
  struct OtherUav {
    core::Vec2 at, v;  // position, velocity
    double radius, t;
    bool holding;
  };
  const std::string uav_, room_;
  std::map<std::string, OtherUav> others_;            // as last heard
  std::map<std::string, core::Vec2> planned_around_;  // as the traffic grid holds them
  std::unique_ptr<core::ObstacleMap> traffic_map_;    // the map with them (their discs)
  std::unique_ptr<core::WeightGrid> traffic_grid_;
  std::unique_ptr<core::AStarPlanner> traffic_planner_;
  std::vector<core::Vec2> last_path_;    // as published
  std::vector<core::Vec2> static_path_;  // of the last plan on the map alone
  double last_fleet_publish_ = -1e9, last_fleet_plan_ = -1e9;
  bool waiting_for_uav_ = false, backing_off_ = false;
  double waiting_since_ = 0;
  std::vector<core::Vec2> track_;  // where it flew, a point every 0.1 m, the last 4 m
};

}  // namespace bilateral::nodes
