// position_controller: the DDS shell of PositionControllerNode
// (bilateral_nodes/position_controller_node.hpp, paper IV): /uav/setpoint + /uav/state ->
// /uav/cmd_vel (AR.Drone convention, core/position_controller.hpp); hover on stale input.
// Its ports are its node class's declaration, bound by DdsBinder.
#include <memory>

#include "bilateral_app/component.hpp"
#include "bilateral_app/dds_binder.hpp"
#include "bilateral_shells/shells.hpp"
#include "bilateral_nodes/position_controller_node.hpp"

namespace app = bilateral::app;
namespace N = bilateral::nodes;

namespace bilateral::shells {

int position_controller_main(int argc, char** argv) {
  std::string scenario_file = app::default_scenario();
  app::ComponentArgs args("position_controller", "PD position controller: /uav/setpoint, /uav/state -> /uav/cmd_vel.");
  args.parser.option("--scenario", "FILE",
                     "scenario: the UAV's radius, r_i and the obstacles (default " + scenario_file + ")",
                     &scenario_file);
  args.parse(argc, argv);
  return app::run_component(args.name, [&] {
    const app::Scenario sc = app::load_scenario(scenario_file);
    const app::ControllerConfig cfg =
        app::controller_config(bilateral::io::YamlDoc::load(args.config), sc, args.overrides);
    if (cfg.on_setpoint)
      LOG_INFO("cmd_vel on each setpoint (trigger: setpoint)");
    else
      LOG_INFO("cmd_vel on state samples, at most " << cfg.rate_hz << " Hz (trigger: state)");
    bilateral::dds::Node node(args.node);
    app::DdsBinder binder(node);
    binder.bind<N::PositionControllerNode>([&](N::PositionControllerNode::Outputs o) {
      return std::make_unique<N::PositionControllerNode>(cfg, &sc.map, o);
    });
    binder.serve_parameters(args.name, args.config, args.overrides);  // the gains: the next command uses them
    // The first command waits for its readers (start_readers), so that a recording has every
    // command from the first (node_replay replays the model on them).
    if (cfg.start_readers > 0)
      binder.wait_for_readers(bilateral::dds::topics::kCmdVel.name, static_cast<uint64_t>(cfg.start_readers));
    binder.run();
    return 0;
  });
}

}  // namespace bilateral::shells
