// feedback_generator (paper VI): /uav/warning -> /operator/haptic. A warning that holds gives
// one cue at once and one every period (3 s) while it holds; none once solved (active=false).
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
namespace WC = bilateral_msgs::msg::Warning_Constants;

int main(int argc, char** argv) {
  bd::NodeOptions opts;
  opts.name = "feedback_generator";
  std::string config = app::default_config("feedback_generator");
  bd::ArgParser p("feedback_generator", "Warnings -> periodic haptic cues for the armband (paper VI).");
  p.option("--config", "FILE", "parameters (default " + config + ")", &config);
  p.dds_options(&opts);
  p.parse(argc, argv);
  return app::run_component("feedback_generator", [&] {
    const auto doc = bilateral::io::YamlDoc::load(config);
    doc.reject_unknown("", {"period", "intensity", "tick_hz", "cue_codes"});
    core::HapticSchedulerParams hp;
    hp.period = doc.get_double("period", 3.0);
    const int intensity = doc.get_int("intensity", 255);
    if (intensity < 1 || intensity > 255) doc.fail("intensity", "must be in 1..255");
    hp.intensity = static_cast<uint8_t>(intensity);
    const double tick_hz = doc.get_double("tick_hz", 20);
    if (!(tick_hz > 0 && tick_hz <= 1000)) doc.fail("tick_hz", "must be in (0, 1000]");
    // Which warning codes the operator feels (default: help requests, state and device loss,
    // collisions). Breaches and target-reached are on the screen only.
    std::vector<int> codes = {WC::HELP_REQUESTED_BLOCKED, WC::STATE_LOST, WC::DEVICE_LOST, WC::COLLISION};
    if (doc.has("cue_codes")) {
      codes.clear();
      for (const auto& c : doc.at("cue_codes")) codes.push_back(c.as<int>());
    }
    std::unique_ptr<core::HapticScheduler> hs;
    try {
      hs = std::make_unique<core::HapticScheduler>(hp);
    } catch (const core::ParameterError& e) {
      doc.fail(e.parameter(), e.what());
    }

    bd::Node node(opts);
    bd::Publisher<bilateral_msgs::msg::HapticCue> cue_pub(node, "/operator/haptic", bd::QosClass::Event);
    std::mutex m;
    uint32_t cue_number = 0;
    bd::Subscriber<bilateral_msgs::msg::Warning> warn_sub(
        node, "/uav/warning", bd::QosClass::Event, [&](const bilateral_msgs::msg::Warning& w) {
          if (std::find(codes.begin(), codes.end(), w.code()) == codes.end()) return;
          std::lock_guard<std::mutex> lock(m);
          hs->on_warning(w.code(), w.active(), app::mono_now());
        });
    app::run_periodic(std::chrono::microseconds(static_cast<int64_t>(1e6 / tick_hz)), [&] {
      std::lock_guard<std::mutex> lock(m);
      for (const auto& c : hs->tick(app::mono_now())) {
        bilateral_msgs::msg::HapticCue cue;
        cue.header(app::header());
        cue.pattern(c.pattern);
        cue.intensity(c.intensity);
        cue.warning_code(c.warning_code);
        cue.cue_number(++cue_number);
        cue_pub.publish(cue);
        LOG_INFO("haptic cue " << cue_number << ": pattern " << int(c.pattern) << " for warning "
                               << int(c.warning_code));
      }
    });
    return 0;
  });
}
