// parameter_handler (paper V): /operator/myo (pose + quantised arm roll) and /operator/gesture
// -> /uav/safety_distance (latched) in discrete levels within [r_i, r_o]. Hold a fist to
// adjust, roll the arm to move the level, release to keep it. Starts (and restarts) at the
// conservative top level r_o.
#include <mutex>

#include "bilateral_app/component.hpp"
#include "bilateral_core/errors.hpp"
#include "bilateral_app/convert.hpp"
#include "bilateral_app/scenario.hpp"
#include "bilateral_core/operator_logic.hpp"
#include "bilateral_dds/pubsub.hpp"
#include "bilateral_io/yaml_access.hpp"

namespace bd = bilateral::dds;
namespace core = bilateral::core;
namespace app = bilateral::app;
namespace SC = bilateral_msgs::msg::SafetyDistance_Constants;

int main(int argc, char** argv) {
  bd::NodeOptions opts;
  opts.name = "parameter_handler";
  std::string config = app::default_config("parameter_handler"), scenario_file = app::default_scenario();
  bd::ArgParser p("parameter_handler", "Myo gestures + arm roll -> /uav/safety_distance in discrete levels (paper V).");
  p.option("--config", "FILE", "parameters (default " + config + ")", &config);
  p.option("--scenario", "FILE", "scenario: r_i, r_o and level count (default " + scenario_file + ")", &scenario_file);
  p.dds_options(&opts);
  p.parse(argc, argv);
  return app::run_component("parameter_handler", [&] {
    const app::Scenario sc = app::load_scenario(scenario_file);
    const auto doc = bilateral::io::YamlDoc::load(config);
    doc.reject_unknown("", {"initial_level", "roll_steps_per_level", "invert_roll"});
    core::ParameterHandlerParams pp;
    pp.r_i = sc.r_i;
    pp.r_o = sc.r_o;
    pp.levels = sc.levels;
    pp.initial_level = doc.get_int("initial_level", -1);
    pp.roll_steps_per_level = doc.get_int("roll_steps_per_level", 1);
    pp.invert_roll = doc.get_bool("invert_roll", false);
    std::unique_ptr<core::ParameterHandler> ph;
    try {
      ph = std::make_unique<core::ParameterHandler>(pp);
    } catch (const core::ParameterError& e) {
      doc.fail(e.parameter(), e.what());
    }

    bd::Node node(opts);
    bd::Publisher<bilateral_msgs::msg::SafetyDistance> rs_pub(node, "/uav/safety_distance", bd::QosClass::Latched);
    std::mutex m;
    auto publish = [&](uint8_t source, const std::string& by) {
      bilateral_msgs::msg::SafetyDistance s;
      s.header(app::header());
      s.r_s(ph->r_s());
      s.r_i(pp.r_i);
      s.r_o(pp.r_o);
      s.level(static_cast<uint8_t>(ph->level()));
      s.level_count(static_cast<uint8_t>(pp.levels));
      s.source(source);
      s.set_by(by);
      rs_pub.publish(s);
      LOG_INFO("r_s = " << ph->r_s() << " m (level " << ph->level() << ")");
    };
    publish(SC::SOURCE_DEFAULT, "parameter_handler");
    // Gesture events are reliable: a fist that begins or ends between two 10 Hz (best-effort)
    // Myo samples is not missed. They carry no roll: the last roll seen is used.
    int last_roll = 9;
    bd::Subscriber<bilateral_msgs::msg::MyoState> myo_sub(node, "/operator/myo", bd::QosClass::CommandStream,
                                                          [&](const bilateral_msgs::msg::MyoState& s) {
                                                            std::lock_guard<std::mutex> lock(m);
                                                            last_roll = s.roll();
                                                            if (ph->on_myo(static_cast<core::Pose>(s.pose()), s.roll()))
                                                              publish(SC::SOURCE_GESTURE, "myo");
                                                          });
    bd::Subscriber<bilateral_msgs::msg::Gesture> gesture_sub(
        node, "/operator/gesture", bd::QosClass::EventKeepAll, [&](const bilateral_msgs::msg::Gesture& g) {
          std::lock_guard<std::mutex> lock(m);
          if (ph->on_myo(static_cast<core::Pose>(g.gesture()), last_roll)) publish(SC::SOURCE_GESTURE, g.source());
        });
    while (!bd::wait_for_shutdown(std::chrono::milliseconds(200))) {
    }
    return 0;
  });
}
