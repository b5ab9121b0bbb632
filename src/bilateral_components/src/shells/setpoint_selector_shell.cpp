// setpoint_selector: the DDS shell of SetpointSelectorNode (bilateral_nodes/setpoint_selector_node.hpp,
// paper IV-A): /uav/state, /uav/path, /uav/safety_distance -> /uav/setpoint, /uav/warning.
#include <memory>
#include <mutex>

#include "bilateral_app/component.hpp"
#include "bilateral_app/parameter_service.hpp"
#include "bilateral_shells/shells.hpp"
#include "bilateral_app/convert.hpp"
#include "bilateral_app/guarded_node.hpp"
#include "bilateral_dds/pubsub.hpp"
#include "bilateral_nodes/setpoint_selector_node.hpp"

namespace bd = bilateral::dds;
namespace app = bilateral::app;
namespace msg = bilateral_msgs::msg;

namespace bilateral::shells {

int setpoint_selector_main(int argc, char** argv) {
  std::string scenario_file = app::default_scenario();
  app::ComponentArgs args("setpoint_selector",
                          "Line-of-sight setpoint selection (Algorithm 1, R_max, relocation, help requests):\n"
                          "/uav/state, /uav/path, /uav/safety_distance -> /uav/setpoint, /uav/warning.");
  args.parser.option("--scenario", "FILE", "scenario with the map (default " + scenario_file + ")", &scenario_file);
  args.parse(argc, argv);
  return app::run_component(args.name, [&] {
    const app::Scenario sc = app::load_scenario(scenario_file);
    const app::SelectorConfig cfg = app::selector_config(bilateral::io::YamlDoc::load(args.config), args.overrides);
    bd::Node node(args.node);
    bd::Publisher<msg::Setpoint> sp_pub(node, bd::topics::kSetpoint);
    bd::Publisher<msg::Warning> warn_pub(node, bd::topics::kWarning);
    app::GuardedNode guard;
    bilateral::nodes::SetpointSelectorNode n(
        sc, cfg,
        {guard.to<msg::Setpoint>([&](const msg::Setpoint& s) { sp_pub.publish(s); }),
         guard.to<msg::Warning>([&](const msg::Warning& w) { warn_pub.publish(w); })},
        app::wall_stamp);
    bd::Subscriber<nav_msgs::msg::Path> path_sub(node, bd::topics::kPath, [&](const nav_msgs::msg::Path& path) {
      guard.run([&] { n.on_path(path, app::mono_now()); });
    });
    std::unique_ptr<bd::Subscriber<msg::SafetyDistance>> rs_sub;
    rs_sub = std::make_unique<bd::Subscriber<msg::SafetyDistance>>(
        node, bd::topics::kSafetyDistance, [&](const msg::SafetyDistance& r) {
          guard.run([&] { n.on_safety_distance(r, rs_sub->current_writer(), app::mono_now()); });
        });
    bd::Subscriber<nav_msgs::msg::Odometry> state_sub(node, bd::topics::kState, [&](const nav_msgs::msg::Odometry& o) {
      guard.run([&] { n.on_state(o, app::mono_now()); });
    });
    // R_max may change while it flies: the next setpoint uses it.
    auto parameters = app::serve_parameters(node, args.name, args.config, args.overrides,
                                            [&](const std::string& key, const rcl_interfaces::msg::ParameterValue& v) {
                                              if (key == "r_max") guard.run([&] { n.set_r_max(v.double_value()); });
                                            });
    app::run_ticks(guard, n);
    return 0;
  });
}

}  // namespace bilateral::shells
