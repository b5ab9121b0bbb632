// task_manager: the DDS shell of TaskManagerNode (bilateral_nodes/task_manager_node.hpp, paper
// II): /operator/right_hand + a fingers-spread /operator/gesture, or a clicked
// /operator/select_target -> /uav/target (latched). The hand position is transformed into the
// map frame by a configurable offset/scale/rotation (the XSens frame is not ours).
// Its ports are its node class's declaration, bound by DdsBinder.
#include <memory>

#include "bilateral_app/component.hpp"
#include "bilateral_app/dds_binder.hpp"
#include "bilateral_shells/shells.hpp"
#include "bilateral_nodes/task_manager_node.hpp"

namespace app = bilateral::app;
namespace N = bilateral::nodes;

namespace bilateral::shells {

int task_manager_main(int argc, char** argv) {
  app::ComponentArgs args("task_manager",
                          "Hand position + fingers-spread, or a GUI click -> /uav/target (single-task, paper II).");
  args.parse(argc, argv);
  return app::run_component(args.name, [&] {
    const app::TaskManagerConfig cfg =
        app::task_manager_config(bilateral::io::YamlDoc::load(args.config), args.overrides);
    bilateral::dds::Node node(args.node);
    app::DdsBinder binder(node);
    binder.bind<N::TaskManagerNode>(
        [&](N::TaskManagerNode::Outputs o) { return std::make_unique<N::TaskManagerNode>(cfg, o, app::wall_stamp); });
    binder.serve_parameters(args.name, args.config, args.overrides);
    binder.run();
    return 0;
  });
}

}  // namespace bilateral::shells
