// parameter_handler: the DDS shell of ParameterHandlerNode
// (bilateral_nodes/parameter_handler_node.hpp, paper V): /operator/myo and /operator/gesture ->
// /uav/safety_distance (latched) in discrete levels within [r_i, r_o]. Hold a fist to adjust,
// roll the arm to move the level, release to keep it; starts at the conservative top level r_o.
// Its ports are its node class's declaration, bound by DdsBinder.
#include <memory>

#include "bilateral_app/component.hpp"
#include "bilateral_app/dds_binder.hpp"
#include "bilateral_shells/shells.hpp"
#include "bilateral_nodes/parameter_handler_node.hpp"

namespace app = bilateral::app;
namespace N = bilateral::nodes;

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
    bilateral::dds::Node node(args.node);
    app::DdsBinder binder(node);
    binder.bind<N::ParameterHandlerNode>([&](N::ParameterHandlerNode::Outputs o) {
      return std::make_unique<N::ParameterHandlerNode>(cfg, o, app::wall_stamp);
    });
    binder.serve_parameters(args.name, args.config, args.overrides);
    binder.run();
    return 0;
  });
}

}  // namespace bilateral::shells
