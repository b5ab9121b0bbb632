// path_generator (paper III): target + state (+ r_s) + map -> path, by A* on the travel
// weight grid. Publishes the map it plans on. Rejects targets outside the map or inside an
// obstacle (TARGET_REJECTED: the previous path stays), redefines unreachable ones
// (TARGET_UNREACHABLE_REDEFINED).
#include <atomic>
#include <mutex>
#include <optional>

#include "bilateral_app/component.hpp"
#include "bilateral_core/errors.hpp"
#include "bilateral_app/convert.hpp"
#include "bilateral_app/params.hpp"
#include "bilateral_app/scenario.hpp"
#include "bilateral_core/astar.hpp"
#include "bilateral_core/safety_limits.hpp"
#include "bilateral_dds/pubsub.hpp"
#include "bilateral_io/yaml_access.hpp"

namespace bd = bilateral::dds;
namespace core = bilateral::core;
namespace app = bilateral::app;
namespace WC = bilateral_msgs::msg::Warning_Constants;

int main(int argc, char** argv) {
  bd::NodeOptions opts;
  opts.name = "path_generator";
  std::string config = app::default_config("path_generator"), scenario_file = app::default_scenario();
  bd::ArgParser p("path_generator",
                  "A* path generator (paper III): /uav/target, /uav/state, /uav/safety_distance -> /uav/path, /map.");
  p.option("--config", "FILE", "parameters (default " + config + ")", &config);
  p.option("--scenario", "FILE", "scenario with the map (default " + scenario_file + ")", &scenario_file);
  p.dds_options(&opts);
  p.parse(argc, argv);
  return app::run_component("path_generator", [&] {
    const app::Scenario sc = app::load_scenario(scenario_file);
    const app::PlannerConfig pc = app::planner_config(bilateral::io::YamlDoc::load(config), sc);
    const core::AStarOptions& aopt = pc.astar;
    const core::RsMode mode = pc.mode;
    const double z = pc.flight_height;

    bd::Node node(opts);
    bd::Publisher<nav_msgs::msg::OccupancyGrid> map_pub(node, "/map", bd::QosClass::Latched);
    bd::Publisher<nav_msgs::msg::Path> path_pub(node, "/uav/path", bd::QosClass::Latched);
    bd::Publisher<bilateral_msgs::msg::Warning> warn_pub(node, "/uav/warning", bd::QosClass::Event);
    map_pub.publish(app::to_occupancy_grid(sc.map));

    std::mutex m;
    std::optional<core::Vec2> state, target;
    double r_s = sc.r_o;
    bool pending = false;  // a target waits for the first state
    std::unique_ptr<core::WeightGrid> grid;
    std::unique_ptr<core::AStarPlanner> planner;
    auto rebuild = [&] {  // the weight table depends on r_s only in the "influenced" mode
      grid = std::make_unique<core::WeightGrid>(app::make_weight_grid(sc, pc, r_s));
      planner = std::make_unique<core::AStarPlanner>(*grid);
    };
    rebuild();

    auto plan = [&] {  // with m held
      if (!target || !state) {
        pending = target.has_value();
        return;
      }
      pending = false;
      const core::Vec2 t = *target;
      if (!sc.map.bounds().contains(t) || !grid->clear_enough(sc.map.d_obs(t))) {
        LOG_WARN("target (" << t.x() << ", " << t.y()
                            << ") rejected: outside the map or closer than the hard clearance " << sc.hard_clearance
                            << " m to an obstacle");
        warn_pub.publish(app::make_warning(WC::TARGET_REJECTED, WC::SEVERITY_WARNING, true, t, "path_generator",
                                           "target outside the map or within the hard clearance of an obstacle: "
                                           "ignored, previous path kept"));
        return;
      }
      const double t0 = app::mono_now();
      const auto r = planner->plan(*state, t, aopt);
      const double ms = (app::mono_now() - t0) * 1e3;
      if (r.status == core::PlanStatus::StartBlocked) {
        LOG_WARN("no traversable node near the UAV: no path");
        return;
      }
      path_pub.publish(app::to_path(r.points, z));
      LOG_INFO("path to (" << r.points.back().x() << ", " << r.points.back().y() << "): " << r.points.size()
                           << " points, " << r.length_m << " m, cost " << r.cost << ", " << r.expansions
                           << " expansions, " << ms << " ms");
      if (r.status == core::PlanStatus::TargetRedefined) {
        warn_pub.publish(app::make_warning(WC::TARGET_UNREACHABLE_REDEFINED, WC::SEVERITY_WARNING, true,
                                           r.points.back(), "path_generator",
                                           "target unreachable: going to the closest reachable point"));
      }
    };

    bd::Subscriber<nav_msgs::msg::Odometry> state_sub(node, "/uav/state", bd::QosClass::StateStream,
                                                      [&](const nav_msgs::msg::Odometry& o) {
                                                        std::lock_guard<std::mutex> lock(m);
                                                        state = app::vec2(o.pose().pose().position());
                                                        if (pending) plan();
                                                      });
    bd::Subscriber<geometry_msgs::msg::PointStamped> target_sub(node, "/uav/target", bd::QosClass::Latched,
                                                                [&](const geometry_msgs::msg::PointStamped& t) {
                                                                  std::lock_guard<std::mutex> lock(m);
                                                                  target = app::vec2(t.point());
                                                                  plan();
                                                                });
    bd::Subscriber<bilateral_msgs::msg::SafetyDistance> rs_sub(
        node, "/uav/safety_distance", bd::QosClass::Latched, [&](const bilateral_msgs::msg::SafetyDistance& s) {
          std::lock_guard<std::mutex> lock(m);
          if (!core::RsLimits{sc.r_i, sc.r_o}.accepts(s.r_s())) return;  // refused (and reported) by the executor
          if (mode != core::RsMode::InfluencedByRs || s.r_s() == r_s) return;
          r_s = s.r_s();
          rebuild();
          plan();  // Fig. 7 left: the path follows r_s
        });
    LOG_INFO("planning on '" << sc.name << "' (" << grid->grid().nx << " x " << grid->grid().ny << " nodes, mode "
                             << core::to_string(mode) << ")");
    while (!bd::wait_for_shutdown(std::chrono::milliseconds(200))) {
    }
    return 0;
  });
}
