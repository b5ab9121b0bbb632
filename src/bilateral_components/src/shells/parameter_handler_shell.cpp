// parameter_handler: the DDS shell of ParameterHandlerNode
// (bilateral_nodes/parameter_handler_node.hpp, paper V): /operator/myo and /operator/gesture ->
// /uav/safety_distance (latched) in discrete levels within [r_i, r_o]. Hold a fist to adjust,
// roll the arm to move the level, release to keep it; starts at the conservative top level r_o.
#include <mutex>

#include "bilateral_app/component.hpp"
#include "bilateral_app/parameter_service.hpp"
#include "bilateral_shells/shells.hpp"
#include "bilateral_app/convert.hpp"
#include "bilateral_app/guarded_node.hpp"
#include "bilateral_dds/pubsub.hpp"
#include "bilateral_nodes/parameter_handler_node.hpp"

namespace bd = bilateral::dds;
namespace app = bilateral::app;
namespace msg = bilateral_msgs::msg;

namespace bilateral::shells {

int parameter_handler_main(int argc, char** argv) {
  std::string scenario_file = app::default_scenario();
  app::ComponentArgs args("parameter_handler",
                          "Myo gestures + arm roll -> /uav/safety_distance in discrete levels (paper V).");
  args.parser.option("--scenario", "FILE", "scenario: r_i, r_o and level count (default " + scenario_file + ")",
                     &scenario_file);
  args.parse(argc, argv);
  return app::run_component(args.name, [&] {
    const app::Scenario sc = app::load_scenario(scenario_file);
    const app::ParameterHandlerConfig cfg =
        app::parameter_handler_config(bilateral::io::YamlDoc::load(args.config), sc, args.overrides);
    bd::Node node(args.node);
    bd::Publisher<msg::SafetyDistance> rs_pub(node, bd::topics::kSafetyDistance);
    app::GuardedNode guard;
    bilateral::nodes::ParameterHandlerNode n(
        cfg, {guard.to<msg::SafetyDistance>([&](const msg::SafetyDistance& s) { rs_pub.publish(s); })},
        app::wall_stamp);
    guard.run([&] { n.start(app::mono_now()); });  // its outputs published now, not at the first input
    bd::Subscriber<msg::MyoState> myo_sub(
        node, bd::topics::kMyo, [&](const msg::MyoState& s) { guard.run([&] { n.on_myo(s, app::mono_now()); }); });
    bd::Subscriber<msg::Gesture> gesture_sub(node, bd::topics::kGesture, [&](const msg::Gesture& g) {
      guard.run([&] { n.on_gesture(g, app::mono_now()); });
    });
    auto parameters =
        app::serve_parameters(node, args.name, args.config, args.overrides);  // ros2 param: read-only here
    while (!bd::wait_for_shutdown(std::chrono::milliseconds(200))) {
    }
    return 0;
  });
}

}  // namespace bilateral::shells
