// task_manager (paper II): /operator/right_hand + a fingers-spread /operator/gesture, or a
// clicked /operator/select_target -> /uav/target (latched). The hand position is transformed
// into the map frame by a configurable offset/scale/rotation (the XSens frame is not ours).
#include <cmath>
#include <mutex>

#include "bilateral_app/component.hpp"
#include "bilateral_core/errors.hpp"
#include "bilateral_app/convert.hpp"
#include "bilateral_core/operator_logic.hpp"
#include "bilateral_dds/pubsub.hpp"
#include "bilateral_io/yaml_access.hpp"

namespace bd = bilateral::dds;
namespace core = bilateral::core;
namespace app = bilateral::app;

int main(int argc, char** argv) {
  bd::NodeOptions opts;
  opts.name = "task_manager";
  std::string config = app::default_config("task_manager");
  bd::ArgParser p("task_manager",
                  "Hand position + fingers-spread, or a GUI click -> /uav/target (single-task, paper II).");
  p.option("--config", "FILE", "parameters (default " + config + ")", &config);
  p.dds_options(&opts);
  p.parse(argc, argv);
  return app::run_component("task_manager", [&] {
    const auto doc = bilateral::io::YamlDoc::load(config);
    doc.reject_unknown("", {"hand_timeout", "hand_to_map"});
    doc.reject_unknown("hand_to_map", {"offset", "scale", "yaw"});
    core::TaskManagerParams tp;
    tp.hand_timeout = doc.get_double("hand_timeout", 0.5);
    const core::Vec2 offset = doc.has("hand_to_map.offset") ? doc.require_vec2("hand_to_map.offset") : core::Vec2(0, 0);
    const double scale = doc.get_double("hand_to_map.scale", 1.0);
    const double yaw = doc.get_double("hand_to_map.yaw", 0.0);
    if (!(scale > 0)) doc.fail("hand_to_map.scale", "must be positive");
    std::unique_ptr<core::TaskManager> tm;
    try {
      tm = std::make_unique<core::TaskManager>(tp);
    } catch (const core::ParameterError& e) {
      doc.fail(e.parameter(), e.what());
    }
    auto to_map = [&](const core::Vec2& h) -> core::Vec2 {  // a Vec2, not a dangling Eigen expression
      const double c = std::cos(yaw), s = std::sin(yaw);
      return offset + scale * core::Vec2(c * h.x() - s * h.y(), s * h.x() + c * h.y());
    };

    bd::Node node(opts);
    bd::Publisher<geometry_msgs::msg::PointStamped> target_pub(node, "/uav/target", bd::QosClass::Latched);
    std::mutex m;
    auto publish = [&](const core::Vec2& t, const char* how) {
      geometry_msgs::msg::PointStamped ps;
      ps.header(app::header());
      ps.point(app::point(t));
      target_pub.publish(ps);
      LOG_INFO("target (" << t.x() << ", " << t.y() << ") from " << how);
    };
    bd::Subscriber<geometry_msgs::msg::PointStamped> hand_sub(
        node, "/operator/right_hand", bd::QosClass::StateStream, [&](const geometry_msgs::msg::PointStamped& h) {
          std::lock_guard<std::mutex> lock(m);
          tm->on_hand(to_map(app::vec2(h.point())), app::mono_now());
        });
    bd::Subscriber<bilateral_msgs::msg::Gesture> gesture_sub(
        node, "/operator/gesture", bd::QosClass::EventKeepAll, [&](const bilateral_msgs::msg::Gesture& g) {
          std::lock_guard<std::mutex> lock(m);
          if (const auto t = tm->on_gesture(static_cast<core::Pose>(g.gesture()), app::mono_now())) {
            publish(*t, "hand + fingers-spread");
          } else if (g.gesture() == static_cast<uint8_t>(core::Pose::FingersSpread)) {
            LOG_WARN("fingers-spread without a fresh hand position: no target");
          }
        });
    bd::Subscriber<geometry_msgs::msg::PointStamped> click_sub(
        node, "/operator/select_target", bd::QosClass::Event, [&](const geometry_msgs::msg::PointStamped& c) {
          std::lock_guard<std::mutex> lock(m);
          if (const auto t = tm->on_click(app::vec2(c.point()), app::mono_now())) publish(*t, "click");
        });
    while (!bd::wait_for_shutdown(std::chrono::milliseconds(200))) {
    }
    return 0;
  });
}
