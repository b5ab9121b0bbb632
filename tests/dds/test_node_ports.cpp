// Both binders of every node bind the ports it declares, and nothing else: for each of the 14
// node classes, the lockstep binder's subscriptions and publishers on the bus, the DDS binder's
// record, and the DataWriters and DataReaders the participant really holds (asked of Fast DDS,
// not of our code) are the declaration's. The docs table of who publishes and subscribes what
// is the one generated from the declarations. A component's dynamic parameters in its table
// are exactly the setters its node declares (DdsBinder::serve_parameters throws otherwise).
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include "bilateral_app/component.hpp"
#include "bilateral_app/dds_binder.hpp"
#include "bilateral_app/lockstep.hpp"
#include "bilateral_app/param_table.hpp"
#include "bilateral_drivers/node_catalog.hpp"
#include "bilateral_nodes/lockstep_binder.hpp"

namespace app = bilateral::app;
namespace N = bilateral::nodes;
namespace drv = bilateral::drivers;

namespace {

// Builds any node class with the shipped configuration (the door scenario).
struct Factory {
  app::Scenario sc = app::load_scenario(std::string(CONFIG_DIR) + "/scenarios/door.yaml");
  app::LockstepConfig cfg = app::load_lockstep_config(sc, std::string(CONFIG_DIR) + "/components", "attentive", {});
  app::TrialPlan plan = app::make_trial_plan(sc, 1, 1);
  std::shared_ptr<N::SupervisionRouter> router =
      std::make_shared<N::SupervisionRouter>(std::vector<std::string>{"/uav1"}, N::stamp_from_seconds);

  template <class Node>
  std::unique_ptr<Node> make(typename Node::Outputs o) {
    const N::Stamper stamp = N::stamp_from_seconds;
    // The device side of the drivers (sockets, serial port in their shells): nowhere here.
    if constexpr (std::is_same_v<Node, drv::NatNetClientNode>) o.command = [](const std::vector<uint8_t>&) {};
    if constexpr (std::is_same_v<Node, drv::ArdroneLinkNode>) {
      o.at = [](const std::string&) {};
      o.navdata_trigger = [] {};
    }
    if constexpr (std::is_same_v<Node, drv::ArmbandLinkNode>)
      o.write = [](const uint8_t*, std::size_t) { return false; };
    if constexpr (std::is_same_v<Node, N::PathGeneratorNode>) return std::make_unique<Node>(sc, cfg.planner, o, stamp);
    if constexpr (std::is_same_v<Node, N::SetpointSelectorNode>)
      return std::make_unique<Node>(sc, cfg.selector, o, stamp);
    if constexpr (std::is_same_v<Node, N::PositionControllerNode>)
      return std::make_unique<Node>(cfg.controller, &sc.map, o);
    if constexpr (std::is_same_v<Node, N::ParameterHandlerNode>)
      return std::make_unique<Node>(cfg.parameter_handler, o, stamp);
    if constexpr (std::is_same_v<Node, N::TaskManagerNode>) return std::make_unique<Node>(cfg.task_manager, o, stamp);
    if constexpr (std::is_same_v<Node, N::FeedbackGeneratorNode>) return std::make_unique<Node>(cfg.feedback, o, stamp);
    if constexpr (std::is_same_v<Node, N::UavSimNode>)
      return std::make_unique<Node>(sc, cfg.sim, 1, plan.start, o, stamp);
    if constexpr (std::is_same_v<Node, N::OperatorSimNode>)
      return std::make_unique<Node>(sc, cfg.op, plan, false, o, stamp, 0.0);
    if constexpr (std::is_same_v<Node, N::MissionMonitorNode>)
      return std::make_unique<Node>(sc, plan, N::MissionMonitorNode::Options{}, 0.0);
    if constexpr (std::is_same_v<Node, drv::NatNetClientNode>)
      return std::make_unique<Node>(typename Node::Config{}, o, stamp, 0.0);
    if constexpr (std::is_same_v<Node, drv::XsensStreamNode>)
      return std::make_unique<Node>(typename Node::Config{}, o, stamp, 0.0);
    if constexpr (std::is_same_v<Node, drv::MyoPollerNode>)
      return std::make_unique<Node>(typename Node::Config{}, o, stamp, "127.0.0.1:5000", 0.0);
    if constexpr (std::is_same_v<Node, drv::ArdroneLinkNode>)
      return std::make_unique<Node>(typename Node::Config{}, o, stamp);
    if constexpr (std::is_same_v<Node, drv::ArmbandLinkNode>)
      return std::make_unique<Node>(typename Node::Config{}, o, 0.0);
    if constexpr (std::is_same_v<Node, N::SupervisionStationNode>) return std::make_unique<Node>(router, o);
    if constexpr (std::is_same_v<Node, N::SupervisedUavNode>) return std::make_unique<Node>(router, 0, o);
  }
};

std::set<std::string> as_set(const std::vector<std::string>& v) { return {v.begin(), v.end()}; }

void expect_same(const N::PortList& declared, const N::PortList& bound, const std::string& binder) {
  EXPECT_EQ(bound.node, declared.node) << binder;
  EXPECT_EQ(bound.inputs, declared.inputs) << declared.node << ", " << binder;
  EXPECT_EQ(bound.outputs, declared.outputs) << declared.node << ", " << binder;
  EXPECT_EQ(bound.has_tick, declared.has_tick) << declared.node << ", " << binder;
  EXPECT_EQ(bound.has_startup, declared.has_startup) << declared.node << ", " << binder;
  EXPECT_EQ(bound.parameters, declared.parameters) << declared.node << ", " << binder;
}

// The contract topics the participant holds writers and readers of, as ROS names (the ROS 2
// graph's own topics left out: ros_discovery_info, the parameter services and events).
void endpoints(const bilateral::dds::Node& p, std::set<std::string>& writers, std::set<std::string>& readers) {
  auto ros_name = [](const std::string& dds) -> std::string {
    if (dds.rfind("rt/", 0) != 0 || dds == "rt/parameter_events") return "";
    return dds.substr(2);
  };
  std::vector<eprosima::fastdds::dds::DataWriter*> ws;
  p.dds_publisher()->get_datawriters(ws);
  for (auto* w : ws)
    if (auto n = ros_name(w->get_topic()->get_name()); !n.empty()) writers.insert(n);
  std::vector<eprosima::fastdds::dds::DataReader*> rs;
  p.dds_subscriber()->get_datareaders(rs);
  for (auto* r : rs)
    if (auto n = ros_name(r->get_topicdescription()->get_name()); !n.empty()) readers.insert(n);
}

}  // namespace

TEST(NodePorts, BothBindersBindExactlyTheDeclaredPortsOfEveryNode) {
  Factory f;
  int checked = 0;
  drv::for_each_node_type([&](auto tag) {
    using Node = typename decltype(tag)::Type;
    const N::PortList declared = N::port_list<Node>();
    SCOPED_TRACE(declared.node);
    EXPECT_FALSE(declared.inputs.empty() && declared.outputs.empty()) << "a node without ports";

    N::LockstepBus bus(0.001);
    N::LockstepBinder lockstep(bus);
    lockstep.bind<Node>([&](typename Node::Outputs o) { return f.make<Node>(std::move(o)); });
    ASSERT_EQ(lockstep.bound().size(), 1u);
    expect_same(declared, lockstep.bound().front(), "lockstep");

    bilateral::dds::NodeOptions opts;
    opts.name = declared.node;
    bilateral::dds::Node participant(opts);
    {
      app::DdsBinder dds(participant);
      dds.bind<Node>([&](typename Node::Outputs o) { return f.make<Node>(std::move(o)); });
      expect_same(declared, dds.bound(), "dds");
      std::set<std::string> writers, readers;
      endpoints(participant, writers, readers);
      EXPECT_EQ(writers, as_set(declared.outputs)) << "the participant's DataWriters";
      EXPECT_EQ(readers, as_set(declared.inputs)) << "the participant's DataReaders";
      const auto& with_table = app::param_components();
      if (std::find(with_table.begin(), with_table.end(), declared.node) != with_table.end()) {
        EXPECT_NO_THROW(dds.serve_parameters(declared.node, app::default_config(declared.node), {}))
            << "the table's dynamic keys are the declared setters";
      }
    }
    ++checked;
  });
  EXPECT_EQ(checked, 16);
}

TEST(NodePorts, TheDocsTableIsTheOneGeneratedFromTheDeclarations) {
  std::ifstream in(std::string(DOCS_DIR) + "/components.md");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string doc = ss.str();
  const std::string begin = "<!-- ports: generated by `bilateral_ports --markdown` -->\n";
  const std::string end = "<!-- ports end -->";
  const auto a = doc.find(begin), b = doc.find(end);
  ASSERT_NE(a, std::string::npos) << "docs/components.md has no generated ports table";
  ASSERT_NE(b, std::string::npos);
  EXPECT_EQ(doc.substr(a + begin.size(), b - a - begin.size()), drv::ports_markdown())
      << "docs/components.md is out of date: regenerate with install/bin/bilateral_ports --markdown";
}

// The declaration itself, against the paper (IV-A): the selector reads the state, the path and
// r_s, and writes setpoints and warnings; R_max is its one run-time parameter. Beyond the paper:
// a fleet's other UAVs, /fleet/position, the one fleet-wide topic.
TEST(NodePorts, TheSetpointSelectorDeclaresThePortsOfThePaper) {
  const N::PortList declared = N::port_list<N::SetpointSelectorNode>();
  EXPECT_EQ(declared.inputs,
            (std::vector<std::string>{"/uav/path", "/uav/safety_distance", "/uav/state", "/fleet/position"}));
  EXPECT_EQ(declared.outputs, (std::vector<std::string>{"/uav/setpoint", "/uav/warning"}));
  EXPECT_EQ(declared.parameters, (std::vector<std::string>{"r_max"}));
  EXPECT_TRUE(declared.has_tick);
  EXPECT_FALSE(declared.has_startup);
}
