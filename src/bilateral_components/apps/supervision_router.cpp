// supervision_router: a fleet's operator station with the real devices (the DDS shell of
// SupervisionRouter, bilateral_nodes/supervision_router.hpp). myo_driver, xsens_driver and
// haptic_driver run on the station without a namespace; this process sends what the operator
// does to the UAV supervised (/uavK/operator/...), supervises the next UAV on a double tap or
// the one the GUI asks for (/operator/supervise), announces it on /operator/supervised, and
// passes every UAV's haptic cues to the one armband with the UAV's number. One participant: the
// station's node bound at its own names, one relay node per UAV bound under its namespace.
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "bilateral_app/component.hpp"
#include "bilateral_app/convert.hpp"
#include "bilateral_app/dds_binder.hpp"
#include "bilateral_io/config_error.hpp"
#include "bilateral_nodes/supervision_router.hpp"

namespace bd = bilateral::dds;
namespace app = bilateral::app;
namespace N = bilateral::nodes;

namespace {
// An output one binder's node produces while another binder's node runs (the station's gesture
// becomes a UAV's, a UAV's cue the station's): published at once, since the binder it belongs
// to would publish it only after a call of its own.
template <class T>
N::Output<T> at_once(N::Output<T> queued, app::DdsBinder& owner) {
  if (!queued) return queued;
  return [queued, &owner](const T& m) {
    queued(m);
    owner.guard().flush();
  };
}
}  // namespace

int main(int argc, char** argv) {
  bd::NodeOptions opts;
  opts.name = "supervision_router";
  std::string fleet_list;
  bd::ArgParser p("supervision_router",
                  "A fleet's operator station with one suit, one Myo and one armband: the devices' topics\n"
                  "(/operator/gesture, /operator/myo, /operator/right_hand) go to the supervised UAV's\n"
                  "namespace only; a double tap supervises the next UAV, /operator/supervise (the GUI) the\n"
                  "one it names; /operator/supervised says which (latched); every UAV's /uavK/operator/haptic\n"
                  "cue goes to /operator/haptic with the UAV's number, which the armband taps first.");
  p.option("--fleet", "NS,NS,...", "the UAVs' namespaces, 1 to 8 (e.g. /uav1,/uav2); the first is supervised at start",
           &fleet_list);
  p.dds_options(&opts);
  p.parse(argc, argv);
  return app::run_component("supervision_router", [&] {
    if (fleet_list.empty()) throw bilateral::io::ConfigError("--fleet", "", "required (the UAVs' namespaces)");
    if (!opts.ns.empty()) throw bilateral::io::ConfigError("--fleet", "", "excludes --ns (it names the namespaces)");
    const std::vector<std::string> fleet = app::fleet_namespaces("--fleet", fleet_list);
    if (fleet.size() > N::SupervisionRouter::kMaxFleet)
      throw bilateral::io::ConfigError("--fleet", "", "at most 8 UAVs (the armband taps a UAV's number up to 8)");
    auto router = std::make_shared<N::SupervisionRouter>(fleet, app::wall_stamp);
    bd::Node node(opts);
    app::DdsBinder station(node);
    std::vector<std::unique_ptr<app::DdsBinder>> uavs;
    for (std::size_t k = 0; k < fleet.size(); ++k) {
      uavs.push_back(std::make_unique<app::DdsBinder>(node, fleet[k]));
      app::DdsBinder& b = *uavs.back();
      b.bind<N::SupervisedUavNode>([&](N::SupervisedUavNode::Outputs o) {
        o.gesture = at_once(o.gesture, b);
        o.myo = at_once(o.myo, b);
        o.hand = at_once(o.hand, b);
        return std::make_unique<N::SupervisedUavNode>(router, k, o);
      });
    }
    station.bind<N::SupervisionStationNode>([&](N::SupervisionStationNode::Outputs o) {
      o.cue = at_once(o.cue, station);
      return std::make_unique<N::SupervisionStationNode>(router, o);
    });
    LOG_INFO("operator station for " << fleet.size() << " UAV(s)");
    std::vector<std::thread> loops;
    for (auto& b : uavs) loops.emplace_back([&b] { b->run(); });
    station.run();
    for (auto& l : loops) l.join();
    const auto c = router->counters();
    node.set_exit_stat("supervised", std::to_string(router->supervised() + 1));
    node.set_exit_stat("switches", std::to_string(c.switches));
    node.set_exit_stat("gestures_routed", std::to_string(c.gestures_routed));
    node.set_exit_stat("myo_routed", std::to_string(c.myo_routed));
    node.set_exit_stat("hands_routed", std::to_string(c.hands_routed));
    node.set_exit_stat("cues_forwarded", std::to_string(c.cues_forwarded));
    node.set_exit_stat("requests_refused", std::to_string(c.requests_refused));
    return 0;
  });
}
