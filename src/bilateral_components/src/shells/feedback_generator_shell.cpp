// feedback_generator: the DDS shell of FeedbackGeneratorNode
// (bilateral_nodes/feedback_generator_node.hpp, paper VI): /uav/warning -> /operator/haptic. A
// warning that holds gives one cue at once and one every period (3 s) while it holds; none once
// solved (active = false).
// Its ports are its node class's declaration, bound by DdsBinder.
#include <memory>

#include "bilateral_app/component.hpp"
#include "bilateral_app/dds_binder.hpp"
#include "bilateral_shells/shells.hpp"
#include "bilateral_nodes/feedback_generator_node.hpp"

namespace app = bilateral::app;
namespace N = bilateral::nodes;

namespace bilateral::shells {

int feedback_generator_main(int argc, char** argv) {
  app::ComponentArgs args("feedback_generator", "Warnings -> periodic haptic cues for the armband (paper VI).");
  args.parse(argc, argv);
  return app::run_component(args.name, [&] {
    const app::FeedbackConfig cfg = app::feedback_config(bilateral::io::YamlDoc::load(args.config), args.overrides);
    bilateral::dds::Node node(args.node);
    app::DdsBinder binder(node);
    binder.bind<N::FeedbackGeneratorNode>([&](N::FeedbackGeneratorNode::Outputs o) {
      return std::make_unique<N::FeedbackGeneratorNode>(cfg, o, app::wall_stamp);
    });
    binder.serve_parameters(args.name, args.config, args.overrides);
    binder.run();
    return 0;
  });
}

}  // namespace bilateral::shells
