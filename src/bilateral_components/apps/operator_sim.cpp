// operator_sim: a simulated supervisor. It sets the scenario's targets through the same topics
// a real operator produces (hand position + fingers-spread, or a click), answers a help cue
// after its reaction time by lowering r_s one level at a time with Myo gestures (hold a fist,
// roll the arm), and raises r_s again once the UAV is through. Profiles: attentive, slow, absent.
// With --devices it wears emulated devices instead of publishing the operator topics itself:
// its hand goes out as an XSens MVN network stream and its Myo is served as the thesis's Myo
// streamer, so xsens_driver and myo_driver are in the loop exactly as with the real suit.
#include <atomic>
#include <memory>
#include <mutex>
#include <optional>

#include "bilateral_app/component.hpp"
#include "bilateral_app/convert.hpp"
#include "bilateral_app/params.hpp"
#include "bilateral_app/scenario.hpp"
#include "bilateral_core/errors.hpp"
#include "bilateral_core/simulated_operator.hpp"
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

int main(int argc, char** argv) {
  bd::NodeOptions opts;
  opts.name = "operator_sim";
  std::string config = app::default_config("operator_sim"), scenario_file = app::default_scenario();
  std::string profile = "attentive";
  int trials = 1, seed = 1;
  bool devices = false;
  std::string device_host = "127.0.0.1";
  int mvn_port = pr::kMvnDefaultPort, myo_port = pr::kMyoDefaultPort;
  bd::ArgParser p("operator_sim",
                  "Simulated supervisor: targets via /operator/right_hand + /operator/gesture (or\n"
                  "/operator/select_target), r_s via /operator/myo + /operator/gesture, in answer to\n"
                  "/operator/haptic help cues.");
  p.option("--config", "FILE", "parameters (default " + config + ")", &config);
  p.option("--scenario", "FILE", "scenario (default " + scenario_file + ")", &scenario_file);
  p.option("--operator", "PROFILE", "attentive (default), slow or absent", &profile);
  p.option("--trials", "N", "number of trials of the plan (default 1)", &trials);
  p.option("--seed", "N", "seed of the trial plan (default 1)", &seed);
  p.flag("--devices",
         "wear emulated devices: the hand as an MVN stream, the Myo as a Myo streamer\n"
         "(run xsens_driver and myo_driver against them) instead of publishing the operator topics",
         &devices);
  p.option("--device-host", "IPV4",
           "--devices: where xsens_driver listens and the Myo streamer binds (default 127.0.0.1)", &device_host);
  p.option("--mvn-port", "PORT", "--devices: xsens_driver's UDP port (default 9763)", &mvn_port);
  p.option("--myo-port", "PORT", "--devices: the Myo streamer's UDP port (default 5000)", &myo_port);
  p.dds_options(&opts);
  p.parse(argc, argv);
  return app::run_component("operator_sim", [&] {
    const app::Scenario sc = app::load_scenario(scenario_file);
    const app::OperatorConfig cfg = app::operator_config(bilateral::io::YamlDoc::load(config), sc, profile);
    const double start_delay = cfg.start_delay;
    const double next_delay = cfg.next_target_delay;
    const std::string& input = cfg.target_input;
    const double myo_rate = cfg.myo_rate_hz;
    const app::TrialPlan plan = app::make_trial_plan(sc, trials, static_cast<uint64_t>(seed));

    for (int port : {mvn_port, myo_port})
      if (port < 1 || port > 65535) throw std::runtime_error("--mvn-port/--myo-port must be 1..65535");
    bd::Node node(opts);
    bd::Publisher<geometry_msgs::msg::PointStamped> click_pub(node, "/operator/select_target", bd::QosClass::Event);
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
      hand_pub = std::make_unique<bd::Publisher<geometry_msgs::msg::PointStamped>>(node, "/operator/right_hand",
                                                                                   bd::QosClass::StateStream);
      myo_pub = std::make_unique<bd::Publisher<bilateral_msgs::msg::MyoState>>(node, "/operator/myo",
                                                                               bd::QosClass::CommandStream);
      gesture_pub = std::make_unique<bd::Publisher<bilateral_msgs::msg::Gesture>>(node, "/operator/gesture",
                                                                                  bd::QosClass::EventKeepAll);
    }
    // A pose must be held long enough for a 10 Hz Myo poll to see it (devices); on DDS an
    // event is an event.
    const double spread_hold = devices ? 0.35 : 0.0;
    int32_t mvn_sample = 0;
    const double t0 = app::mono_now();

    const auto sim = std::make_unique<core::SimulatedOperator>(cfg.params);

    std::mutex m;
    // What the operator sees (GUI) and feels (armband).
    std::optional<core::Vec2> x_c, x_p;
    int level = sc.levels - 1;
    bool reached = false;
    uint8_t pose = GC::REST;
    uint32_t gesture_number = 0;
    std::size_t next_target = 0;
    double next_target_t = app::mono_now() + start_delay;
    core::Vec2 hand = plan.start.head<2>();
    double select_t = -1;   // fingers-spread pending at this time
    double release_t = -1;  // back to rest at this time

    auto set_pose = [&](uint8_t new_pose) {  // with m held: a pose change is a gesture event
      if (new_pose == pose) return;
      if (devices) {  // myo_driver sees the change at its next poll and makes the event
        pose = new_pose;
        return;
      }
      bilateral_msgs::msg::Gesture g;
      g.header(app::header());
      g.gesture(new_pose);
      g.previous(pose);
      g.event_number(++gesture_number);
      g.source("operator_sim");
      pose = new_pose;
      gesture_pub->publish(g);
    };

    bd::Subscriber<bilateral_msgs::msg::Setpoint> sp_sub(node, "/uav/setpoint", bd::QosClass::CommandStream,
                                                         [&](const bilateral_msgs::msg::Setpoint& s) {
                                                           std::lock_guard<std::mutex> lock(m);
                                                           x_c = app::vec2(s.x_c_measured());
                                                           x_p = app::vec2(s.x_p());
                                                         });
    bd::Subscriber<bilateral_msgs::msg::SafetyDistance> rs_sub(
        node, "/uav/safety_distance", bd::QosClass::Latched, [&](const bilateral_msgs::msg::SafetyDistance& r) {
          std::lock_guard<std::mutex> lock(m);
          if (!bilateral::core::RsLimits{sc.r_i, sc.r_o}.accepts(r.r_s())) return;  // refused by the executor too
          level = r.level();
        });
    bd::Subscriber<bilateral_msgs::msg::HapticCue> cue_sub(node, "/operator/haptic", bd::QosClass::Event,
                                                           [&](const bilateral_msgs::msg::HapticCue& c) {
                                                             std::lock_guard<std::mutex> lock(m);
                                                             if (c.warning_code() == WC::HELP_REQUESTED_BLOCKED)
                                                               sim->on_help_cue(app::mono_now());
                                                           });
    bd::Subscriber<bilateral_msgs::msg::Warning> warn_sub(node, "/uav/warning", bd::QosClass::Event,
                                                          [&](const bilateral_msgs::msg::Warning& w) {
                                                            std::lock_guard<std::mutex> lock(m);
                                                            if (w.code() == WC::TARGET_REACHED && w.active())
                                                              reached = true;
                                                          });

    LOG_INFO("profile '" << profile << "', " << plan.targets.size() << " target(s), input " << input);
    double last_myo_t = 0;
    // One cycle per hand sample (hand_rate_hz, the suit's stream rate); the supervisor's
    // decisions and the Myo are evaluated in the same cycle.
    app::run_periodic(std::chrono::microseconds(static_cast<int64_t>(1e6 / cfg.hand_rate_hz)), [&] {
      std::lock_guard<std::mutex> lock(m);
      const double t = app::mono_now();
      // Targets, one after the other: the next one once the UAV reports the last reached.
      if (reached) {
        reached = false;
        if (next_target < plan.targets.size()) next_target_t = t + next_delay;
      }
      if (next_target < plan.targets.size() && t >= next_target_t && select_t < 0) {
        const core::Vec2 target = plan.targets[next_target];
        if (input == "click") {
          geometry_msgs::msg::PointStamped ps;
          ps.header(app::header());
          ps.point(app::point(target));
          click_pub.publish(ps);
          ++next_target;
          next_target_t = 1e300;
          LOG_INFO("clicked target (" << target.x() << ", " << target.y() << ")");
        } else {
          hand = target;  // point at it, then spread the fingers
          select_t = t + 0.3;
        }
      }
      if (release_t >= 0 && t >= release_t) {
        set_pose(GC::REST);
        release_t = -1;
      }
      if (select_t >= 0 && t >= select_t) {
        set_pose(GC::FINGERS_SPREAD);
        if (spread_hold > 0) {
          release_t = t + spread_hold;
        } else {
          set_pose(GC::REST);
        }
        select_t = -1;
        ++next_target;
        next_target_t = 1e300;
        LOG_INFO("selected target (" << hand.x() << ", " << hand.y() << ") with fingers-spread");
      }
      // Help: the simulated supervisor decides; its Myo inputs go out as a real Myo's would.
      const int before = sim->interventions();
      const core::OperatorInputs in = sim->update(t, x_c, x_p, x_c ? sc.map.d_obs(*x_c) : 0.0, level);
      if (!devices) {
        for (core::Pose g : in.gesture_events) set_pose(static_cast<uint8_t>(g));
      } else if (release_t < 0) {
        // A Myo streamer reports the pose held now, not events: follow the supervisor's current
        // pose (after a fingers-spread hold, whatever it decided meanwhile).
        set_pose(static_cast<uint8_t>(in.pose));
      }
      if (sim->interventions() > before) LOG_INFO("fist: adjusting r_s from level " << level);
      const int roll = in.roll;
      if (devices) {
        // The suit: all 23 segments, the right hand where the operator points (the MVN frame
        // is the map frame here: xsens_driver's default transform).
        std::vector<bilateral::device_side::MvnSegmentPose> segs(23);
        for (int k = 0; k < 23; ++k) {
          segs[static_cast<std::size_t>(k)].segment_id = k + 1;
          segs[static_cast<std::size_t>(k)].z = 1.0;
        }
        auto& right_hand = segs[pr::kMvnRightHand - 1];
        right_hand.x = hand.x();
        right_hand.y = hand.y();
        right_hand.z = 1.2;
        for (const auto& bytes :
             bilateral::device_side::mvn_pose_datagrams({}, ++mvn_sample, static_cast<uint32_t>((t - t0) * 1000), segs))
          mvn_sock->send_to(mvn_to, bytes.data(), bytes.size());
        // The Myo streamer: answer every GET DATA waiting with the pose held now.
        uint8_t buf[64];
        sockaddr_in from{};
        long n;
        while ((n = myo_sock->receive(buf, sizeof buf, 0, &from)) >= 0) {
          if (!bilateral::device_side::is_get_data(buf, static_cast<std::size_t>(n))) continue;
          static const char* const kPoseNames[] = {"rest", "fist", "waveIn", "waveOut", "fingersSpread", "doubleTap"};
          bilateral::device_side::MyoReading ms;
          ms.pose = pose < 6 ? kPoseNames[pose] : "unknown";
          ms.roll = roll;
          const auto reply = bilateral::device_side::myo_streamer_reply(ms);
          myo_sock->send_to(from, reply.data(), reply.size());
        }
        return;
      }
      // The devices stream continuously: hand at 100 Hz, Myo at its rate.
      geometry_msgs::msg::PointStamped h;
      h.header(app::header());
      h.point(app::point(hand, 1.2));
      hand_pub->publish(h);
      if (t - last_myo_t >= 1.0 / myo_rate) {
        last_myo_t = t;
        bilateral_msgs::msg::MyoState s;
        s.header(app::header());
        s.pose(pose);
        s.arm(bilateral_msgs::msg::MyoState_Constants::ARM_RIGHT);
        s.unlocked(true);
        s.roll(static_cast<uint8_t>(roll));
        s.pitch(9);
        s.yaw(9);
        myo_pub->publish(s);
      }
    });
    return 0;
  });
}
