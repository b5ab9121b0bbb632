// parameter_handler: the DDS shell of ParameterHandlerNode
// (bilateral_nodes/parameter_handler_node.hpp, paper V): /operator/myo and /operator/gesture ->
// /uav/safety_distance (latched) in discrete levels within [r_i, r_o]. Hold a fist to adjust,
// roll the arm to move the level, release to keep it; starts at the conservative top level r_o.
#include <mutex>

#include "bilateral_app/component.hpp"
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
  bd::NodeOptions opts;
  opts.name = "parameter_handler";
  std::string config = app::default_config("parameter_handler"), scenario_file = app::default_scenario();
  bd::ArgParser p("parameter_handler", "Myo gestures + arm roll -> /uav/safety_distance in discrete levels (paper V).");
  p.option("--config", "FILE", "parameters (default " + config + ")", &config);
  p.option("--scenario", "FILE", "scenario: r_i, r_o and level count (default " + scenario_file + ")", &scenario_file);
  std::vector<std::string> overrides;
  app::param_options(p, "parameter_handler", &overrides);
  p.dds_options(&opts);
  p.parse(argc, argv);
  return app::run_component("parameter_handler", [&] {
    const app::Scenario sc = app::load_scenario(scenario_file);
    const app::ParameterHandlerConfig cfg =
        app::parameter_handler_config(bilateral::io::YamlDoc::load(config), sc, overrides);
    bd::Node node(opts);
    bd::Publisher<msg::SafetyDistance> rs_pub(node, bd::topics::kSafetyDistance);
    app::GuardedNode guard;
    bilateral::nodes::ParameterHandlerNode n(
        cfg, {guard.to<msg::SafetyDistance>([&](const msg::SafetyDistance& s) { rs_pub.publish(s); })},
        app::wall_stamp);
    n.start(app::mono_now());
    bd::Subscriber<msg::MyoState> myo_sub(
        node, bd::topics::kMyo, [&](const msg::MyoState& s) { guard.run([&] { n.on_myo(s, app::mono_now()); }); });
    bd::Subscriber<msg::Gesture> gesture_sub(node, bd::topics::kGesture, [&](const msg::Gesture& g) {
      guard.run([&] { n.on_gesture(g, app::mono_now()); });
    });
    while (!bd::wait_for_shutdown(std::chrono::milliseconds(200))) {
    }
    return 0;
  });
}

}  // namespace bilateral::shells
