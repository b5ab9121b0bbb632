// position_controller: the DDS shell of PositionControllerNode
// (bilateral_nodes/position_controller_node.hpp, paper IV): /uav/setpoint + /uav/state ->
// /uav/cmd_vel (AR.Drone convention, core/position_controller.hpp); hover on stale input.
#include <mutex>

#include "bilateral_app/component.hpp"
#include "bilateral_app/parameter_service.hpp"
#include "bilateral_shells/shells.hpp"
#include "bilateral_app/convert.hpp"
#include "bilateral_app/guarded_node.hpp"
#include "bilateral_dds/pubsub.hpp"
#include "bilateral_nodes/position_controller_node.hpp"

namespace bd = bilateral::dds;
namespace app = bilateral::app;

namespace bilateral::shells {

int position_controller_main(int argc, char** argv) {
  app::ComponentArgs args("position_controller", "PD position controller: /uav/setpoint, /uav/state -> /uav/cmd_vel.");
  args.parse(argc, argv);
  return app::run_component(args.name, [&] {
    const app::ControllerConfig cfg = app::controller_config(bilateral::io::YamlDoc::load(args.config), args.overrides);
    if (cfg.on_setpoint)
      LOG_INFO("cmd_vel on each setpoint (trigger: setpoint)");
    else
      LOG_INFO("cmd_vel on state samples, at most " << cfg.rate_hz << " Hz (trigger: state)");
    bd::Node node(args.node);
    bd::Publisher<geometry_msgs::msg::Twist> cmd_pub(node, bd::topics::kCmdVel);
    app::GuardedNode guard;
    bilateral::nodes::PositionControllerNode n(
        cfg, {guard.to<geometry_msgs::msg::Twist>([&](const geometry_msgs::msg::Twist& c) { cmd_pub.publish(c); })});
    bd::Subscriber<bilateral_msgs::msg::Setpoint> sp_sub(
        node, bd::topics::kSetpoint,
        [&](const bilateral_msgs::msg::Setpoint& s) { guard.run([&] { n.on_setpoint(s, app::mono_now()); }); });
    bd::Subscriber<nav_msgs::msg::Odometry> state_sub(node, bd::topics::kState, [&](const nav_msgs::msg::Odometry& o) {
      guard.run([&] { n.on_state(o, app::mono_now()); });
    });
    // The gains may change while it flies: the next command uses them.
    auto parameters = app::serve_parameters(node, args.name, args.config, args.overrides,
                                            [&](const std::string& key, const rcl_interfaces::msg::ParameterValue& v) {
                                              guard.run([&] { n.set_gain(key, v.double_value()); });
                                            });
    app::run_ticks(guard, n);
    return 0;
  });
}

}  // namespace bilateral::shells
