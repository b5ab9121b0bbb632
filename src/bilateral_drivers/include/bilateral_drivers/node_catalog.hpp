// Every node class of the system, components and drivers, in the order of docs/components.md:
// the one list the generated ports table (bilateral_ports --markdown) and the binder test walk.
#pragma once
#include <string>
#include <vector>

#include "bilateral_app/param_table.hpp"
#include "bilateral_drivers/ardrone_link_node.hpp"
#include "bilateral_drivers/driver_params.hpp"
#include "bilateral_drivers/armband_link_node.hpp"
#include "bilateral_drivers/myo_poller_node.hpp"
#include "bilateral_drivers/natnet_client_node.hpp"
#include "bilateral_drivers/xsens_stream_node.hpp"
#include "bilateral_nodes/feedback_generator_node.hpp"
#include "bilateral_nodes/mission_monitor_node.hpp"
#include "bilateral_nodes/operator_sim_node.hpp"
#include "bilateral_nodes/parameter_handler_node.hpp"
#include "bilateral_nodes/path_generator_node.hpp"
#include "bilateral_dds/contract.hpp"
#include "bilateral_nodes/ports.hpp"
#include "bilateral_nodes/position_controller_node.hpp"
#include "bilateral_nodes/setpoint_selector_node.hpp"
#include "bilateral_nodes/supervision_router.hpp"
#include "bilateral_nodes/task_manager_node.hpp"
#include "bilateral_nodes/uav_sim_node.hpp"

namespace bilateral::drivers {

template <class Node>
struct NodeType {
  using Type = Node;
};

/// f(NodeType<Node>{}) for every node class.
template <class F>
void for_each_node_type(F&& f) {
  f(NodeType<nodes::PathGeneratorNode>{});
  f(NodeType<nodes::SetpointSelectorNode>{});
  f(NodeType<nodes::PositionControllerNode>{});
  f(NodeType<nodes::ParameterHandlerNode>{});
  f(NodeType<nodes::TaskManagerNode>{});
  f(NodeType<nodes::FeedbackGeneratorNode>{});
  f(NodeType<nodes::UavSimNode>{});
  f(NodeType<nodes::OperatorSimNode>{});
  f(NodeType<nodes::MissionMonitorNode>{});
  f(NodeType<nodes::SupervisionStationNode>{});
  f(NodeType<nodes::SupervisedUavNode>{});
  f(NodeType<NatNetClientNode>{});
  f(NodeType<XsensStreamNode>{});
  f(NodeType<MyoPollerNode>{});
  f(NodeType<ArdroneLinkNode>{});
  f(NodeType<ArmbandLinkNode>{});
}

/// Every node's declaration, written down.
inline std::vector<nodes::PortList> all_port_lists() {
  std::vector<nodes::PortList> all;
  for_each_node_type([&](auto tag) { all.push_back(nodes::port_list<typename decltype(tag)::Type>()); });
  return all;
}

/// The DDS topics a node writes and reads: "rt<ns><topic>" for each declared port ("rt<topic>"
/// for a fleet-wide one), the ROS 2
/// graph's ros_discovery_info (every participant announces itself), and for a node with a
/// parameter table its six parameter services ("rq<ns>/<node>/*" read, "rr<ns>/<node>/*"
/// written) and its parameter events. Empty lists for an unknown node. What a least-privilege
/// permissions file grants it (launch_scripts/keystore.sh).
struct DdsTopics {
  std::vector<std::string> publish, subscribe;
};
inline DdsTopics dds_topics(const std::string& node, std::string ns) {
  if (!ns.empty() && ns.front() != '/') ns = "/" + ns;
  while (!ns.empty() && ns.back() == '/') ns.pop_back();
  DdsTopics t;
  for (const auto& l : all_port_lists()) {
    if (l.node != node) continue;
    // dds_topic_name: the one mapping, which leaves a fleet-wide topic (/fleet/position) unprefixed.
    for (const auto& o : l.outputs) t.publish.push_back(dds::dds_topic_name(ns, o));
    for (const auto& i : l.inputs) t.subscribe.push_back(dds::dds_topic_name(ns, i));
    t.publish.push_back("ros_discovery_info");
    bool serves = false;
    driver_names();  // registers the drivers' tables
    try {
      app::param_table(node);
      serves = true;
    } catch (const std::out_of_range&) {
    }
    if (serves) {
      t.publish.push_back("rt" + ns + "/parameter_events");
      t.publish.push_back("rr" + ns + "/" + node + "/*");
      t.subscribe.push_back("rq" + ns + "/" + node + "/*");
    }
  }
  return t;
}

/// The ports table of docs/components.md, generated from the declarations.
inline std::string ports_markdown() {
  auto join = [](const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
    return s.empty() ? std::string("none") : s;
  };
  std::string md = "| node | subscribes | publishes | start-up | tick | set at run time |\n|---|---|---|---|---|---|\n";
  for (const auto& l : all_port_lists()) {
    md += "| `" + l.node + "` | " + join(l.inputs) + " | " + join(l.outputs) + " | " + (l.has_startup ? "yes" : "") +
          " | " + (l.has_tick ? "yes" : "") + " | " + join(l.parameters) + " |\n";
  }
  return md;
}

}  // namespace bilateral::drivers
