// feedback_generator: the DDS shell of FeedbackGeneratorNode
// (bilateral_nodes/feedback_generator_node.hpp, paper VI): /uav/warning -> /operator/haptic. A
// warning that holds gives one cue at once and one every period (3 s) while it holds; none once
// solved (active = false).
#include <mutex>

#include "bilateral_app/component.hpp"
#include "bilateral_app/parameter_service.hpp"
#include "bilateral_shells/shells.hpp"
#include "bilateral_app/convert.hpp"
#include "bilateral_app/guarded_node.hpp"
#include "bilateral_dds/pubsub.hpp"
#include "bilateral_nodes/feedback_generator_node.hpp"

namespace bd = bilateral::dds;
namespace app = bilateral::app;

namespace bilateral::shells {

int feedback_generator_main(int argc, char** argv) {
  app::ComponentArgs args("feedback_generator", "Warnings -> periodic haptic cues for the armband (paper VI).");
  args.parse(argc, argv);
  return app::run_component(args.name, [&] {
    const app::FeedbackConfig cfg = app::feedback_config(bilateral::io::YamlDoc::load(args.config), args.overrides);
    bd::Node node(args.node);
    bd::Publisher<bilateral_msgs::msg::HapticCue> cue_pub(node, bd::topics::kHaptic);
    app::GuardedNode guard;
    bilateral::nodes::FeedbackGeneratorNode n(
        cfg, {guard.to<bilateral_msgs::msg::HapticCue>([&](const bilateral_msgs::msg::HapticCue& c) {
          cue_pub.publish(c);
        })},
        app::wall_stamp);
    bd::Subscriber<bilateral_msgs::msg::Warning> warn_sub(
        node, bd::topics::kWarning,
        [&](const bilateral_msgs::msg::Warning& w) { guard.run([&] { n.on_warning(w, app::mono_now()); }); });
    auto parameters =
        app::serve_parameters(node, args.name, args.config, args.overrides);  // ros2 param: read-only here
    app::run_ticks(guard, n);
    return 0;
  });
}

}  // namespace bilateral::shells
