// task_manager: the DDS shell of TaskManagerNode (bilateral_nodes/task_manager_node.hpp, paper
// II): /operator/right_hand + a fingers-spread /operator/gesture, or a clicked
// /operator/select_target -> /uav/target (latched). The hand position is transformed into the
// map frame by a configurable offset/scale/rotation (the XSens frame is not ours).
#include <mutex>

#include "bilateral_app/component.hpp"
#include "bilateral_app/parameter_service.hpp"
#include "bilateral_shells/shells.hpp"
#include "bilateral_app/convert.hpp"
#include "bilateral_app/guarded_node.hpp"
#include "bilateral_dds/pubsub.hpp"
#include "bilateral_nodes/task_manager_node.hpp"

namespace bd = bilateral::dds;
namespace app = bilateral::app;
using geometry_msgs::msg::PointStamped;

namespace bilateral::shells {

int task_manager_main(int argc, char** argv) {
  app::ComponentArgs args("task_manager",
                          "Hand position + fingers-spread, or a GUI click -> /uav/target (single-task, paper II).");
  args.parse(argc, argv);
  return app::run_component(args.name, [&] {
    const app::TaskManagerConfig cfg =
        app::task_manager_config(bilateral::io::YamlDoc::load(args.config), args.overrides);
    bd::Node node(args.node);
    bd::Publisher<PointStamped> target_pub(node, bd::topics::kTarget);
    app::GuardedNode guard;
    bilateral::nodes::TaskManagerNode n(
        cfg, {guard.to<PointStamped>([&](const PointStamped& t) { target_pub.publish(t); })}, app::wall_stamp);
    bd::Subscriber<PointStamped> hand_sub(node, bd::topics::kRightHand, [&](const PointStamped& h) {
      guard.run([&] { n.on_hand(h, app::mono_now()); });
    });
    bd::Subscriber<bilateral_msgs::msg::Gesture> gesture_sub(
        node, bd::topics::kGesture,
        [&](const bilateral_msgs::msg::Gesture& g) { guard.run([&] { n.on_gesture(g, app::mono_now()); }); });
    bd::Subscriber<PointStamped> click_sub(node, bd::topics::kSelectTarget, [&](const PointStamped& c) {
      guard.run([&] { n.on_click(c, app::mono_now()); });
    });
    auto parameters =
        app::serve_parameters(node, args.name, args.config, args.overrides);  // ros2 param: read-only here
    while (!bd::wait_for_shutdown(std::chrono::milliseconds(200))) {
    }
    return 0;
  });
}

}  // namespace bilateral::shells
