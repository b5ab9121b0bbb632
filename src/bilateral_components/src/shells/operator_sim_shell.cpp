// operator_sim: the DDS shell of OperatorSimNode (bilateral_nodes/operator_sim_node.hpp), a
// simulated supervisor: targets through the topics a real operator produces, help cues answered
// by lowering r_s with Myo gestures, r_s raised again once through. Profiles: attentive, slow,
// absent.
// With --devices it wears emulated devices instead of publishing the operator topics itself:
// its hand goes out as an XSens MVN network stream and its Myo is served as the thesis's Myo
// streamer, so xsens_driver and myo_driver are in the loop exactly as with the real suit.
#include <atomic>
#include <memory>
#include <mutex>
#include <optional>

#include "bilateral_app/component.hpp"
#include "bilateral_app/parameter_service.hpp"
#include "bilateral_shells/shells.hpp"
#include "bilateral_app/convert.hpp"
#include "bilateral_app/guarded_node.hpp"
#include "bilateral_app/params.hpp"
#include "bilateral_app/scenario.hpp"
#include "bilateral_core/errors.hpp"
#include "bilateral_nodes/operator_sim_node.hpp"
#include "bilateral_core/safety_limits.hpp"
#include "bilateral_dds/pubsub.hpp"
#include "bilateral_io/yaml_access.hpp"
#include "bilateral_device_emulation/mvn_streamer.hpp"
#include "bilateral_device_emulation/myo_streamer_device.hpp"
#include "bilateral_protocols/mvn.hpp"
#include "bilateral_protocols/myo_streamer.hpp"
#include "bilateral_protocols/udp.hpp"

namespace bd = bilateral::dds;
namespace core = bilateral::core;
namespace app = bilateral::app;
namespace pr = bilateral::protocols;
namespace WC = bilateral_msgs::msg::Warning_Constants;
namespace GC = bilateral_msgs::msg::Gesture_Constants;

namespace bilateral::shells {

int operator_sim_main(int argc, char** argv) {
  std::string scenario_file = app::default_scenario();
  std::string profile = "attentive";
  int trials = 1, seed = 1;
  bool devices = false;
  std::string device_host = "127.0.0.1";
  int mvn_port = pr::kMvnDefaultPort, myo_port = pr::kMyoDefaultPort;
  app::ComponentArgs args("operator_sim",
                          "Simulated supervisor: targets via /operator/right_hand + /operator/gesture (or\n"
                          "/operator/select_target), r_s via /operator/myo + /operator/gesture, in answer to\n"
                          "/operator/haptic help cues.");
  args.parser.option("--scenario", "FILE", "scenario (default " + scenario_file + ")", &scenario_file);
  args.parser.option("--operator", "PROFILE", "attentive (default), slow or absent", &profile);
  args.parser.option("--trials", "N", "number of trials of the plan (default 1)", &trials);
  args.parser.option("--seed", "N", "seed of the trial plan (default 1)", &seed);
  args.parser.flag("--devices",
                   "wear emulated devices: the hand as an MVN stream, the Myo as a Myo streamer\n"
                   "(run xsens_driver and myo_driver against them) instead of publishing the operator topics",
                   &devices);
  args.parser.option("--device-host", "IPV4",
                     "--devices: where xsens_driver listens and the Myo streamer binds (default 127.0.0.1)",
                     &device_host);
  args.parser.option("--mvn-port", "PORT", "--devices: xsens_driver's UDP port (default 9763)", &mvn_port);
  args.parser.option("--myo-port", "PORT", "--devices: the Myo streamer's UDP port (default 5000)", &myo_port);
  args.parse(argc, argv);
  return app::run_component(args.name, [&] {
    const app::Scenario sc = app::load_scenario(scenario_file);
    const app::OperatorConfig cfg =
        app::operator_config(bilateral::io::YamlDoc::load(args.config), sc, profile, args.overrides);
    const app::TrialPlan plan = app::make_trial_plan(sc, trials, static_cast<uint64_t>(seed));

    for (int port : {mvn_port, myo_port})
      if (port < 1 || port > 65535) throw std::runtime_error("--mvn-port/--myo-port must be 1..65535");
    bd::Node node(args.node);
    bd::Publisher<geometry_msgs::msg::PointStamped> click_pub(node, bd::topics::kSelectTarget);
    // The operator topics come either from here or, with --devices, from the drivers.
    std::unique_ptr<bd::Publisher<geometry_msgs::msg::PointStamped>> hand_pub;
    std::unique_ptr<bd::Publisher<bilateral_msgs::msg::MyoState>> myo_pub;
    std::unique_ptr<bd::Publisher<bilateral_msgs::msg::Gesture>> gesture_pub;
    std::unique_ptr<pr::UdpSocket> mvn_sock, myo_sock;
    sockaddr_in mvn_to{};
    if (devices) {
      mvn_sock = std::make_unique<pr::UdpSocket>("0.0.0.0", 0);
      mvn_to = pr::UdpSocket::address(device_host, static_cast<uint16_t>(mvn_port));
      myo_sock = std::make_unique<pr::UdpSocket>(device_host, static_cast<uint16_t>(myo_port));
      LOG_INFO("devices: MVN stream to " << device_host << ":" << mvn_port << ", Myo streamer on " << device_host << ":"
                                         << myo_port);
    } else {
      hand_pub = std::make_unique<bd::Publisher<geometry_msgs::msg::PointStamped>>(node, bd::topics::kRightHand);
      myo_pub = std::make_unique<bd::Publisher<bilateral_msgs::msg::MyoState>>(node, bd::topics::kMyo);
      gesture_pub = std::make_unique<bd::Publisher<bilateral_msgs::msg::Gesture>>(node, bd::topics::kGesture);
    }
    app::GuardedNode guard;
    const double t0 = app::mono_now();
    bilateral::nodes::OperatorSimNode n(
        sc, cfg, plan, devices,
        {guard.to<geometry_msgs::msg::PointStamped>(
             [&](const geometry_msgs::msg::PointStamped& c) { click_pub.publish(c); }),
         guard.to<geometry_msgs::msg::PointStamped>(
             [&](const geometry_msgs::msg::PointStamped& h) { hand_pub->publish(h); }),
         guard.to<bilateral_msgs::msg::MyoState>([&](const bilateral_msgs::msg::MyoState& s) { myo_pub->publish(s); }),
         guard.to<bilateral_msgs::msg::Gesture>(
             [&](const bilateral_msgs::msg::Gesture& g) { gesture_pub->publish(g); })},
        app::wall_stamp, t0);
    bd::Subscriber<bilateral_msgs::msg::Setpoint> sp_sub(
        node, bd::topics::kSetpoint,
        [&](const bilateral_msgs::msg::Setpoint& s) { guard.run([&] { n.on_setpoint(s, app::mono_now()); }); });
    bd::Subscriber<bilateral_msgs::msg::SafetyDistance> rs_sub(
        node, bd::topics::kSafetyDistance, [&](const bilateral_msgs::msg::SafetyDistance& r) {
          guard.run([&] { n.on_safety_distance(r, app::mono_now()); });
        });
    bd::Subscriber<bilateral_msgs::msg::HapticCue> cue_sub(
        node, bd::topics::kHaptic,
        [&](const bilateral_msgs::msg::HapticCue& c) { guard.run([&] { n.on_haptic(c, app::mono_now()); }); });
    bd::Subscriber<bilateral_msgs::msg::Warning> warn_sub(
        node, bd::topics::kWarning,
        [&](const bilateral_msgs::msg::Warning& w) { guard.run([&] { n.on_warning(w, app::mono_now()); }); });
    LOG_INFO("profile '" << profile << "', " << plan.targets.size() << " target(s), input " << cfg.target_input);
    int32_t mvn_sample = 0;
    auto parameters =
        app::serve_parameters(node, args.name, args.config, args.overrides);  // ros2 param: read-only here
    app::run_periodic(std::chrono::microseconds(static_cast<int64_t>(n.tick_period() * 1e6)), [&] {
      const double t = app::mono_now();
      guard.run([&] { n.tick(t); });
      if (!devices) return;
      std::lock_guard<std::mutex> lock(guard.mutex());  // the devices show the node's state
      // The suit: all 23 segments, the right hand where the operator points (the MVN frame is
      // the map frame here: xsens_driver's default transform).
      std::vector<bilateral::device_side::MvnSegmentPose> segs(23);
      for (int k = 0; k < 23; ++k) {
        segs[static_cast<std::size_t>(k)].segment_id = k + 1;
        segs[static_cast<std::size_t>(k)].z = 1.0;
      }
      auto& right_hand = segs[pr::kMvnRightHand - 1];
      right_hand.x = n.hand().x();
      right_hand.y = n.hand().y();
      right_hand.z = 1.2;
      for (const auto& bytes :
           bilateral::device_side::mvn_pose_datagrams({}, ++mvn_sample, static_cast<uint32_t>((t - t0) * 1000), segs))
        mvn_sock->send_to(mvn_to, bytes.data(), bytes.size());
      // The Myo streamer: answer every GET DATA waiting with the pose held now.
      uint8_t buf[64];
      sockaddr_in from{};
      long k;
      while ((k = myo_sock->receive(buf, sizeof buf, 0, &from)) >= 0) {
        if (!bilateral::device_side::is_get_data(buf, static_cast<std::size_t>(k))) continue;
        static const char* const kPoseNames[] = {"rest", "fist", "waveIn", "waveOut", "fingersSpread", "doubleTap"};
        bilateral::device_side::MyoReading ms;
        ms.pose = n.pose() < 6 ? kPoseNames[n.pose()] : "unknown";
        ms.roll = n.roll();
        const auto reply = bilateral::device_side::myo_streamer_reply(ms);
        myo_sock->send_to(from, reply.data(), reply.size());
      }
    });
    return 0;
  });
}

}  // namespace bilateral::shells
