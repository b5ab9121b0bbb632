// path_generator: the DDS shell of PathGeneratorNode (bilateral_nodes/path_generator_node.hpp,
// paper III): /uav/target + /uav/state (+ /uav/safety_distance) -> /uav/path and /map, A* on the
// travel weight grid; rejected and redefined targets on /uav/warning.
// Its ports are its node class's declaration, bound by DdsBinder.
#include <memory>

#include "bilateral_app/component.hpp"
#include "bilateral_app/dds_binder.hpp"
#include "bilateral_shells/shells.hpp"
#include "bilateral_nodes/path_generator_node.hpp"

namespace app = bilateral::app;
namespace N = bilateral::nodes;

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
    bilateral::dds::Node node(args.node);
    app::DdsBinder binder(node);
    binder.bind<N::PathGeneratorNode>([&](N::PathGeneratorNode::Outputs o) {
      return std::make_unique<N::PathGeneratorNode>(sc, pc, o, app::wall_stamp, node.ros_namespace());
    });
    binder.serve_parameters(args.name, args.config, args.overrides);
    binder.run();
    return 0;
  });
}

}  // namespace bilateral::shells
