// path_generator: the DDS shell of PathGeneratorNode (bilateral_nodes/path_generator_node.hpp,
// paper III): /uav/target + /uav/state (+ /uav/safety_distance) -> /uav/path and /map, A* on the
// travel weight grid; rejected and redefined targets on /uav/warning.
#include <mutex>

#include "bilateral_app/component.hpp"
#include "bilateral_app/parameter_service.hpp"
#include "bilateral_shells/shells.hpp"
#include "bilateral_app/convert.hpp"
#include "bilateral_app/guarded_node.hpp"
#include "bilateral_dds/pubsub.hpp"
#include "bilateral_nodes/path_generator_node.hpp"

namespace bd = bilateral::dds;
namespace app = bilateral::app;

namespace bilateral::shells {

int path_generator_main(int argc, char** argv) {
  std::string scenario_file = app::default_scenario();
  app::ComponentArgs args(
      "path_generator",
      "A* path generator (paper III): /uav/target, /uav/state, /uav/safety_distance -> /uav/path, /map.");
  args.parser.option("--scenario", "FILE", "scenario with the map (default " + scenario_file + ")", &scenario_file);
  args.parse(argc, argv);
  return app::run_component(args.name, [&] {
    const app::Scenario sc = app::load_scenario(scenario_file);
    const app::PlannerConfig pc = app::planner_config(bilateral::io::YamlDoc::load(args.config), sc, args.overrides);
    bd::Node node(args.node);
    bd::Publisher<nav_msgs::msg::OccupancyGrid> map_pub(node, bd::topics::kMap);
    bd::Publisher<nav_msgs::msg::Path> path_pub(node, bd::topics::kPath);
    bd::Publisher<bilateral_msgs::msg::Warning> warn_pub(node, bd::topics::kWarning);
    app::GuardedNode guard;
    bilateral::nodes::PathGeneratorNode n(
        sc, pc,
        {guard.to<nav_msgs::msg::OccupancyGrid>([&](const nav_msgs::msg::OccupancyGrid& g) { map_pub.publish(g); }),
         guard.to<nav_msgs::msg::Path>([&](const nav_msgs::msg::Path& path) { path_pub.publish(path); }),
         guard.to<bilateral_msgs::msg::Warning>([&](const bilateral_msgs::msg::Warning& w) { warn_pub.publish(w); })},
        app::wall_stamp);
    guard.run([&] { n.start(app::mono_now()); });  // its outputs published now, not at the first input
    bd::Subscriber<nav_msgs::msg::Odometry> state_sub(node, bd::topics::kState, [&](const nav_msgs::msg::Odometry& o) {
      guard.run([&] { n.on_state(o, app::mono_now()); });
    });
    bd::Subscriber<geometry_msgs::msg::PointStamped> target_sub(
        node, bd::topics::kTarget,
        [&](const geometry_msgs::msg::PointStamped& t) { guard.run([&] { n.on_target(t, app::mono_now()); }); });
    bd::Subscriber<bilateral_msgs::msg::SafetyDistance> rs_sub(
        node, bd::topics::kSafetyDistance, [&](const bilateral_msgs::msg::SafetyDistance& s) {
          guard.run([&] { n.on_safety_distance(s, app::mono_now()); });
        });
    auto parameters =
        app::serve_parameters(node, args.name, args.config, args.overrides);  // ros2 param: read-only here
    while (!bd::wait_for_shutdown(std::chrono::milliseconds(200))) {
    }
    return 0;
  });
}

}  // namespace bilateral::shells
