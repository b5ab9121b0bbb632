// operator_sim: the DDS shell of OperatorSimNode (bilateral_nodes/operator_sim_node.hpp), a
// simulated supervisor: targets through the topics a real operator produces, help cues answered
// by lowering r_s with Myo gestures, r_s raised again once through. Profiles: attentive, slow,
// absent.
// With --devices it wears emulated devices instead of publishing the operator topics itself:
// its hand goes out as an XSens MVN network stream and its Myo is served as the thesis's Myo
// streamer (bilateral_device_emulation/operator_wearables.hpp), so xsens_driver and myo_driver
// are in the loop exactly as with the real suit. Its ports are its node class's declaration.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>
#include <mutex>

#include "bilateral_app/component.hpp"
#include "bilateral_io/config_error.hpp"
#include "bilateral_app/dds_binder.hpp"
#include "bilateral_device_emulation/operator_wearables.hpp"
#include "bilateral_shells/shells.hpp"
#include "bilateral_app/convert.hpp"
#include "bilateral_app/params.hpp"
#include "bilateral_app/scenario.hpp"
#include "bilateral_nodes/operator_sim_node.hpp"
#include "bilateral_protocols/mvn.hpp"
#include "bilateral_protocols/myo_streamer.hpp"
#include "bilateral_protocols/udp.hpp"

namespace bd = bilateral::dds;
namespace core = bilateral::core;
namespace app = bilateral::app;
namespace pr = bilateral::protocols;
namespace N = bilateral::nodes;

namespace bilateral::shells {
namespace {

// Where the emulated devices of --devices are served.
struct DeviceEndpoints {
  std::string host;
  int mvn_port, myo_port;
};

// With devices (--fleet --devices): one suit and one Myo for the whole fleet, read by
// xsens_driver and myo_driver and given to the supervised UAV by the operator station
// (supervision_router). The supervisor acts for the UAV it serves only once the station
// supervises it (/operator/supervised, an input of every OperatorSimNode; the Attention's gate),
// and double-taps until it does (StationTaps); the suit shows the served UAV's hand, the Myo its
// pose and roll.
class FleetWearables {
 public:
  FleetWearables(const DeviceEndpoints& at, std::vector<std::string> fleet)
      : fleet_(std::move(fleet)),
        mvn_sock_("0.0.0.0", 0),
        mvn_to_(pr::UdpSocket::address(at.host, static_cast<uint16_t>(at.mvn_port))),
        myo_sock_(at.host, static_cast<uint16_t>(at.myo_port)) {
    LOG_INFO("devices: MVN stream to " << at.host << ":" << at.mvn_port << ", Myo streamer on " << at.host << ":"
                                       << at.myo_port << ", one suit and Myo for the fleet's operator station");
  }
  /// Whether UAV k's node (its station_uav()) may act: the station supervises it, no tap held.
  bool ready(std::size_t k, const N::OperatorSimNode& n) const {
    std::lock_guard<std::mutex> l(m_);
    return n.station_uav() == fleet_[k] && !taps_.tapping(app::mono_now());
  }
  /// Serves the devices at t from the served UAV's node (nullptr: nobody is served).
  void serve(int served, const N::OperatorSimNode* n, double t, double t0) {
    uint8_t pose = 0;
    int roll = 9;
    int supervised = -1;
    if (n) {
      hand_ = n->hand();
      pose = n->pose();
      roll = n->roll();
      for (std::size_t k = 0; k < fleet_.size(); ++k)
        if (fleet_[k] == n->station_uav()) supervised = static_cast<int>(k);
    }
    {
      std::lock_guard<std::mutex> l(m_);
      if (auto tap = taps_.pose(served, supervised, t)) pose = *tap;
    }
    for (const auto& bytes : wearables_.suit_sample(hand_.x(), hand_.y(), static_cast<uint32_t>((t - t0) * 1000)))
      mvn_sock_.send_to(mvn_to_, bytes.data(), bytes.size());
    uint8_t buf[64];
    sockaddr_in from{};
    long k;
    while ((k = myo_sock_.receive(buf, sizeof buf, 0, &from)) >= 0) {
      if (auto reply = wearables_.myo_reply(buf, static_cast<std::size_t>(k), pose, roll))
        myo_sock_.send_to(from, reply->data(), reply->size());
    }
  }
  int taps() const {
    std::lock_guard<std::mutex> l(m_);
    return taps_.taps();
  }

 private:
  mutable std::mutex m_;  // taps_: served from the first binder's loop, read by every UAV's gate
  const std::vector<std::string> fleet_;
  pr::UdpSocket mvn_sock_;
  sockaddr_in mvn_to_;
  pr::UdpSocket myo_sock_;
  N::StationTaps taps_;
  bilateral::device_side::OperatorWearables wearables_;
  core::Vec2 hand_ = core::Vec2::Zero();
};

// --fleet: one supervisor for several UAVs, each run under its namespace. One participant (no
// namespace of its own), one OperatorSimNode per UAV bound under the UAV's namespace, UAV K
// flying the plan of seed + K - 1 of its scenario (as launch_scripts/fleet_experiment.sh seeds
// its runs; in a shared room each UAV's scenario has its own start and target), all sharing one
// Attention: the operator serves one UAV at a time. The nodes keep references to their scenario
// and configuration: both vectors are complete before the first node is made.
int serve_fleet(const app::ComponentArgs& args, const std::vector<std::string>& fleet,
                const std::vector<app::Scenario>& scenarios, const std::vector<app::OperatorConfig>& configs,
                int trials, int seed, const DeviceEndpoints* devices) {
  bd::Node node(args.node);
  auto attention = std::make_shared<N::Attention>();
  std::unique_ptr<FleetWearables> wearables;
  if (devices) wearables = std::make_unique<FleetWearables>(*devices, fleet);
  std::vector<std::unique_ptr<app::DdsBinder>> binders;
  std::vector<N::OperatorSimNode*> nodes;
  for (std::size_t k = 0; k < fleet.size(); ++k) {
    binders.push_back(std::make_unique<app::DdsBinder>(node, fleet[k]));
    if (devices)  // the drivers reading the devices publish these, through the station
      for (const char* t : {bd::topics::kRightHand.name, bd::topics::kMyo.name, bd::topics::kGesture.name})
        binders.back()->leave_unbound(t);
    const app::Scenario& sc = scenarios[k];
    const app::TrialPlan plan = app::make_trial_plan(sc, trials, static_cast<uint64_t>(seed + static_cast<int>(k)));
    auto& n = binders.back()->bind<N::OperatorSimNode>([&](N::OperatorSimNode::Outputs o) {
      auto p = std::make_unique<N::OperatorSimNode>(sc, configs[k], plan, devices != nullptr, o, app::wall_stamp,
                                                    N::OperatorSimNode::kStartAtFirstTick);
      p->share_attention(attention, static_cast<int>(k), fleet[k].substr(1));
      return p;
    });
    nodes.push_back(&n);
  }
  // Called in UAV k's tick, under its binder's lock: its node's state may be read.
  if (wearables)
    attention->set_gate(
        [&](int k) { return wearables->ready(static_cast<std::size_t>(k), *nodes[static_cast<std::size_t>(k)]); });
  LOG_INFO("one supervisor for " << fleet.size() << " UAV(s), " << trials << " target(s) each, input "
                                 << configs.front().target_input);
  binders.front()->serve_parameters(args.name, args.config, args.overrides);
  std::vector<std::thread> loops;
  for (std::size_t k = 1; k < binders.size(); ++k) loops.emplace_back([&, k] { binders[k]->run(); });
  const double t0 = app::mono_now();
  binders.front()->run([&] {
    if (!wearables) return false;
    const int served = attention->served();
    const double t = app::mono_now();
    if (served < 0) {
      wearables->serve(served, nullptr, t, t0);
    } else {
      std::lock_guard<std::mutex> lock(binders[static_cast<std::size_t>(served)]->guard().mutex());
      wearables->serve(served, nodes[static_cast<std::size_t>(served)], t, t0);
    }
    return false;
  });
  for (auto& l : loops) l.join();
  int reselections = 0;
  std::string first = "[";
  double latest = 0;
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    std::lock_guard<std::mutex> lock(binders[k]->guard().mutex());
    reselections += nodes[k]->reselections();
    const double f = nodes[k]->first_target_after();
    latest = (f < 0 || latest < 0) ? -1 : std::max(latest, f);
    char v[32];
    std::snprintf(v, sizeof v, "%s%.3f", k ? "," : "", f);
    first += v;
  }
  char v[32];
  std::snprintf(v, sizeof v, "%.3f", latest);
  node.set_exit_stat("reselections", std::to_string(reselections));
  node.set_exit_stat("first_target_after_s", v);
  node.set_exit_stat("first_target_after_s_per_uav", first + "]");
  node.set_exit_stat("services", std::to_string(attention->handovers()));
  if (wearables) node.set_exit_stat("station_taps", std::to_string(wearables->taps()));
  return 0;
}

}  // namespace

int operator_sim_main(int argc, char** argv) {
  std::string scenario_file = app::default_scenario();
  std::string profile = "attentive";
  int trials = 1, seed = 1;
  bool devices = false;
  std::string device_host = "127.0.0.1";
  int mvn_port = pr::kMvnDefaultPort, myo_port = pr::kMyoDefaultPort;
  std::string fleet_list, fleet_scenarios;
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
  args.parser.option("--fleet", "NS,NS,...",
                     "one supervisor for several UAVs, each run under its namespace (e.g. /uav1,/uav2; UAV K\n"
                     "flies the plan of --seed + K - 1): it serves one UAV at a time, the others wait (not\n"
                     "with --ns); with --devices one suit and Myo for all, through a fleet's operator station\n"
                     "(supervision_router): it double-taps until the station supervises the UAV it serves",
                     &fleet_list);
  args.parser.option("--fleet-scenarios", "FILE,FILE,...",
                     "with --fleet: each UAV's own scenario, one per namespace in --fleet's order (a room the\n"
                     "UAVs share: each its own start and target, as fleet_scenarios writes them; default:\n"
                     "--scenario for every UAV)",
                     &fleet_scenarios);
  args.parse(argc, argv);
  return app::run_component(args.name, [&] {
    const app::Scenario sc = app::load_scenario(scenario_file);
    const app::OperatorConfig cfg =
        app::operator_config(bilateral::io::YamlDoc::load(args.config), sc, profile, args.overrides);
    for (int port : {mvn_port, myo_port})
      if (port < 1 || port > 65535) throw bilateral::io::ConfigError("--mvn-port/--myo-port", "", "must be 1..65535");
    if (!fleet_list.empty()) {
      if (!args.node.ns.empty())
        throw bilateral::io::ConfigError("--fleet", "", "excludes --ns (it names the namespaces)");
      const std::vector<std::string> fleet = app::fleet_namespaces("--fleet", fleet_list);
      std::vector<app::Scenario> scenarios;
      if (fleet_scenarios.empty()) {
        scenarios.assign(fleet.size(), sc);
      } else {
        std::stringstream in(fleet_scenarios);
        for (std::string file; std::getline(in, file, ',');) {
          if (file.empty()) throw bilateral::io::ConfigError("--fleet-scenarios", "", "an empty file name");
          scenarios.push_back(app::load_scenario(file));
        }
        if (scenarios.size() != fleet.size())
          throw bilateral::io::ConfigError("--fleet-scenarios", "",
                                           std::to_string(scenarios.size()) + " scenario(s) for " +
                                               std::to_string(fleet.size()) + " namespace(s) of --fleet");
      }
      std::vector<app::OperatorConfig> configs;
      for (const app::Scenario& s : scenarios)
        configs.push_back(app::operator_config(bilateral::io::YamlDoc::load(args.config), s, profile, args.overrides));
      const DeviceEndpoints at{device_host, mvn_port, myo_port};
      return serve_fleet(args, fleet, scenarios, configs, trials, seed, devices ? &at : nullptr);
    }
    if (!fleet_scenarios.empty())
      throw bilateral::io::ConfigError("--fleet-scenarios", "", "needs --fleet (the namespaces it belongs to)");
    const app::TrialPlan plan = app::make_trial_plan(sc, trials, static_cast<uint64_t>(seed));
    bd::Node node(args.node);
    app::DdsBinder binder(node);
    // With --devices the operator topics come from the drivers reading the emulated devices.
    std::unique_ptr<pr::UdpSocket> mvn_sock, myo_sock;
    sockaddr_in mvn_to{};
    if (devices) {
      for (const char* t : {bd::topics::kRightHand.name, bd::topics::kMyo.name, bd::topics::kGesture.name})
        binder.leave_unbound(t);
      mvn_sock = std::make_unique<pr::UdpSocket>("0.0.0.0", 0);
      mvn_to = pr::UdpSocket::address(device_host, static_cast<uint16_t>(mvn_port));
      myo_sock = std::make_unique<pr::UdpSocket>(device_host, static_cast<uint16_t>(myo_port));
      LOG_INFO("devices: MVN stream to " << device_host << ":" << mvn_port << ", Myo streamer on " << device_host << ":"
                                         << myo_port);
    }
    const double t0 = app::mono_now();
    // The start delay runs from the first decision cycle, which follows the parameter services'
    // creation (up to 0.2 s later on a loaded host): node_replay knows the cycles, not the start.
    auto& n = binder.bind<N::OperatorSimNode>([&](N::OperatorSimNode::Outputs o) {
      return std::make_unique<N::OperatorSimNode>(sc, cfg, plan, devices, o, app::wall_stamp,
                                                  N::OperatorSimNode::kStartAtFirstTick);
    });
    LOG_INFO("profile '" << profile << "', " << plan.targets.size() << " target(s), input " << cfg.target_input);
    binder.serve_parameters(args.name, args.config, args.overrides);
    bilateral::device_side::OperatorWearables wearables;
    binder.run([&] {
      if (!devices) return false;
      std::lock_guard<std::mutex> lock(binder.guard().mutex());  // the devices show the node's state
      const double t = app::mono_now();
      for (const auto& bytes :
           wearables.suit_sample(n.hand().x(), n.hand().y(), static_cast<uint32_t>((t - t0) * 1000)))
        mvn_sock->send_to(mvn_to, bytes.data(), bytes.size());
      uint8_t buf[64];
      sockaddr_in from{};
      long k;
      while ((k = myo_sock->receive(buf, sizeof buf, 0, &from)) >= 0) {
        if (auto reply = wearables.myo_reply(buf, static_cast<std::size_t>(k), n.pose(), n.roll()))
          myo_sock->send_to(from, reply->data(), reply->size());
      }
      return false;
    });
    {
      std::lock_guard<std::mutex> lock(binder.guard().mutex());
      node.set_exit_stat("reselections", std::to_string(n.reselections()));
      char first[32];
      std::snprintf(first, sizeof first, "%.3f", n.first_target_after());
      node.set_exit_stat("first_target_after_s", first);
    }
    return 0;
  });
}

}  // namespace bilateral::shells
