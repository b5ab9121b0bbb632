// setpoint_selector: the DDS shell of SetpointSelectorNode (bilateral_nodes/setpoint_selector_node.hpp,
// paper IV-A): /uav/state, /uav/path, /uav/safety_distance -> /uav/setpoint, /uav/warning.
// Its ports are its node class's declaration, bound by DdsBinder.
#include <memory>

#include "bilateral_app/component.hpp"
#include "bilateral_app/dds_binder.hpp"
#include "bilateral_shells/shells.hpp"
#include "bilateral_nodes/setpoint_selector_node.hpp"

namespace app = bilateral::app;
namespace N = bilateral::nodes;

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
    bilateral::dds::Node node(args.node);
    app::DdsBinder binder(node);
    binder.bind<N::SetpointSelectorNode>([&](N::SetpointSelectorNode::Outputs o) {
      return std::make_unique<N::SetpointSelectorNode>(sc, cfg, o, app::wall_stamp, node.ros_namespace());
    });
    binder.serve_parameters(args.name, args.config, args.overrides);  // R_max: the next setpoint uses it
    binder.run();
    return 0;
  });
}

}  // namespace bilateral::shells
