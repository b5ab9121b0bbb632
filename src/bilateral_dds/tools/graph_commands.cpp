// bilateral_topic's ROS 2 graph commands, speaking what `ros2 node` and `ros2 param` speak:
//   nodes                      the nodes on the domain (from every participant's ros_discovery_info)
//   node info NODE             its publishers, subscribers and services (GUIDs matched with DDS discovery)
//   param list NODE            param get NODE NAME      param describe NODE NAME
//   param set NODE NAME VALUE  (VALUE as YAML: 0.4 is a double, 3 an integer, true a boolean)
// through the node's rcl_interfaces parameter services (service.hpp: rmw_fastrtps's matching).
#include "graph_commands.hpp"

#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "bilateral_dds/parameter_server.hpp"
#include "bilateral_dds/ros_graph.hpp"
#include "bilateral_dds/service.hpp"
#include "rmw_dds_common/msg/ParticipantEntitiesInfoPubSubTypes.h"

namespace bilateral::dds {
namespace fdds = eprosima::fastdds::dds;
namespace PT = rcl_interfaces::msg::ParameterType_Constants;
using eprosima::fastrtps::rtps::GUID_t;

namespace {

std::string gid_key(const rmw_dds_common::msg::Gid& g) { return std::string(g.data().begin(), g.data().end()); }
std::string gid_key(const GUID_t& guid) { return gid_key(to_gid(guid)); }

// "nav_msgs::msg::dds_::Path_" -> "nav_msgs/msg/Path"
std::string ros_type(std::string t) {
  const auto dds = t.find("::dds_::");
  if (dds != std::string::npos) t.erase(dds, 6);
  if (!t.empty() && t.back() == '_') t.pop_back();
  std::string out;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t.compare(i, 2, "::") == 0) {
      out += '/';
      ++i;
    } else {
      out += t[i];
    }
  }
  return out;
}

struct Endpoint {
  std::string topic, type;
  bool reader = false;
};

// Everything discovered: endpoints by GUID, and the latest ros_discovery_info of each participant.
class GraphListener : public fdds::DomainParticipantListener {
 public:
  void on_publisher_discovery(fdds::DomainParticipant*, eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override {
    std::lock_guard<std::mutex> l(m_);
    endpoints_[gid_key(info.info.guid())] = {info.info.topicName().to_string(), info.info.typeName().to_string(),
                                             false};
  }
  void on_subscriber_discovery(fdds::DomainParticipant*,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override {
    std::lock_guard<std::mutex> l(m_);
    endpoints_[gid_key(info.info.guid())] = {info.info.topicName().to_string(), info.info.typeName().to_string(), true};
  }
  std::map<std::string, Endpoint> endpoints() const {
    std::lock_guard<std::mutex> l(m_);
    return endpoints_;
  }

 private:
  mutable std::mutex m_;
  std::map<std::string, Endpoint> endpoints_;
};

struct NodeEntry {
  std::string fqn;  // "/setpoint_selector", "/uav1/setpoint_selector"
  std::vector<std::string> readers, writers;
};

std::string fqn(const std::string& ns, const std::string& name) { return (ns == "/" ? "" : ns) + "/" + name; }

// Reads every participant's ros_discovery_info for `seconds`.
std::vector<NodeEntry> discover_nodes(Node& node, double seconds) {
  fdds::TypeSupport type(new rmw_dds_common::msg::ParticipantEntitiesInfoPubSubType());
  auto* topic = node.raw_topic(kRosDiscoveryTopic, type);
  fdds::DataReaderQos q = reader_qos(QosClass::Latched, node.options().timing);
  q.history().kind = fdds::KEEP_ALL_HISTORY_QOS;  // as rmw_fastrtps's graph reader
  auto* reader = node.dds_subscriber()->create_datareader(topic, q);
  if (reader == nullptr) throw DdsSetupError("cannot read ros_discovery_info");
  std::map<std::string, rmw_dds_common::msg::ParticipantEntitiesInfo> latest;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    rmw_dds_common::msg::ParticipantEntitiesInfo info;
    fdds::SampleInfo si;
    while (reader->take_next_sample(&info, &si) == ReturnCode_t::RETCODE_OK)
      if (si.valid_data) latest[gid_key(info.gid())] = info;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  node.dds_subscriber()->delete_datareader(reader);
  const std::string own = gid_key(node.participant()->guid());
  std::vector<NodeEntry> out;
  for (const auto& [gid, info] : latest) {
    if (gid == own) continue;
    for (const auto& n : info.node_entities_info_seq()) {
      NodeEntry e;
      e.fqn = fqn(n.node_namespace(), n.node_name());
      for (const auto& g : n.reader_gid_seq()) e.readers.push_back(gid_key(g));
      for (const auto& g : n.writer_gid_seq()) e.writers.push_back(gid_key(g));
      out.push_back(e);
    }
  }
  std::sort(out.begin(), out.end(), [](const NodeEntry& a, const NodeEntry& b) { return a.fqn < b.fqn; });
  return out;
}

std::string json_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    o += c;
  }
  return o;
}

std::string json_list(const std::vector<std::string>& xs) {
  std::string o = "[";
  for (std::size_t k = 0; k < xs.size(); ++k) o += (k ? ",\"" : "\"") + json_escape(xs[k]) + "\"";
  return o + "]";
}

// ROS names of a node's endpoints, sorted into ros2 node info's sections.
struct NodeInfo {
  std::vector<std::string> publishers, subscribers, service_servers, service_clients;
};
NodeInfo node_info(const NodeEntry& e, const std::map<std::string, Endpoint>& endpoints) {
  NodeInfo info;
  auto add = [&](const std::string& gid, bool reader) {
    const auto it = endpoints.find(gid);
    if (it == endpoints.end()) return;
    const std::string& t = it->second.topic;
    const std::string type = ros_type(it->second.type);
    auto strip = [&](const std::string& suffix) {
      return t.substr(2, t.size() - 2 - (t.size() >= suffix.size() + 2 ? suffix.size() : 0));
    };
    if (t.rfind("rt/", 0) == 0) {
      (reader ? info.subscribers : info.publishers).push_back(t.substr(2) + ": " + type);
    } else if (t.rfind("rq/", 0) == 0) {  // a request reader is a server, a request writer a client
      std::string srv_type = type.substr(0, type.rfind("_Request"));
      (reader ? info.service_servers : info.service_clients).push_back(strip("Request") + ": " + srv_type);
    }
  };
  for (const auto& g : e.readers) add(g, true);
  for (const auto& g : e.writers) add(g, false);
  for (auto* v : {&info.publishers, &info.subscribers, &info.service_servers, &info.service_clients})
    std::sort(v->begin(), v->end());
  return info;
}

const NodeEntry* find_node(const std::vector<NodeEntry>& nodes, const std::string& name) {
  const std::string want = name.empty() || name[0] == '/' ? name : "/" + name;
  for (const auto& n : nodes)
    if (n.fqn == want) return &n;
  return nullptr;
}

std::string value_json(const rcl_interfaces::msg::ParameterValue& v) {
  std::ostringstream os;
  os << "{\"type\":\"" << parameter_type_name(v.type()) << "\",\"value\":";
  switch (v.type()) {
    case PT::PARAMETER_STRING:
      os << "\"" << json_escape(v.string_value()) << "\"";
      break;
    case PT::PARAMETER_NOT_SET:
      os << "null";
      break;
    default:
      os << parameter_value_text(v);
  }
  os << "}";
  return os.str();
}

// VALUE as ros2 param set reads it: YAML; an integer literal is an integer, a number a double.
rcl_interfaces::msg::ParameterValue parse_value(const std::string& text) {
  rcl_interfaces::msg::ParameterValue v;
  const YAML::Node n = YAML::Load(text);
  auto scalar = [](const YAML::Node& s, rcl_interfaces::msg::ParameterValue& out) {
    const std::string t = s.Scalar();
    long long i;
    double d;
    bool b;
    std::istringstream is(t);
    if ((is >> i) && is.eof()) {
      out.type(PT::PARAMETER_INTEGER);
      out.integer_value(i);
    } else if (YAML::convert<double>::decode(s, d) && t.find_first_not_of("0123456789+-.eE") == std::string::npos) {
      out.type(PT::PARAMETER_DOUBLE);
      out.double_value(d);
    } else if (YAML::convert<bool>::decode(s, b)) {
      out.type(PT::PARAMETER_BOOL);
      out.bool_value(b);
    } else {
      out.type(PT::PARAMETER_STRING);
      out.string_value(t);
    }
  };
  if (n.IsSequence()) {
    bool all_int = true;
    for (const auto& e : n) {
      rcl_interfaces::msg::ParameterValue x;
      scalar(e, x);
      all_int &= x.type() == PT::PARAMETER_INTEGER;
    }
    v.type(all_int ? PT::PARAMETER_INTEGER_ARRAY : PT::PARAMETER_DOUBLE_ARRAY);
    for (const auto& e : n) {
      if (all_int)
        v.integer_array_value().push_back(e.as<long long>());
      else
        v.double_array_value().push_back(e.as<double>());
    }
  } else {
    scalar(n, v);
  }
  return v;
}

template <class Req, class Resp>
std::optional<Resp> call(Node& node, const std::string& service, const Req& req, double timeout_s) {
  ServiceClient<Req, Resp> client(node, service);
  const auto timeout = std::chrono::milliseconds(static_cast<int64_t>(timeout_s * 1000));
  if (!client.wait_for_service(timeout)) return std::nullopt;
  return client.call(req, timeout);
}

int fail(const std::string& why) {
  std::fprintf(stderr, "bilateral_topic: %s\n", why.c_str());
  return 1;
}

}  // namespace

bool is_graph_command(const std::string& command) {
  return command == "nodes" || command == "node" || command == "param";
}

int run_graph_command(NodeOptions options, const std::vector<std::string>& args, double timeout_s, bool json) {
  GraphListener listener;
  options.discovery_listener = &listener;
  const double wait = timeout_s > 0 ? timeout_s : 2.0;
  Node node(options);
  const std::string command = args.empty() ? "" : args[0];
  auto need = [&](std::size_t n, const char* usage) {
    if (args.size() < n) throw std::invalid_argument(std::string("usage: bilateral_topic ") + usage);
  };
  if (command == "nodes") {
    const auto nodes = discover_nodes(node, wait);
    std::vector<std::string> names;
    for (const auto& n : nodes) names.push_back(n.fqn);
    if (json) {
      std::printf("{\"nodes\":%s}\n", json_list(names).c_str());
    } else {
      for (const auto& n : names) std::printf("%s\n", n.c_str());
    }
    return 0;
  }
  if (command == "node") {
    need(3, "node info NODE");
    if (args[1] != "info") throw std::invalid_argument("unknown 'node' command '" + args[1] + "' (info)");
    const auto nodes = discover_nodes(node, wait);
    const NodeEntry* e = find_node(nodes, args[2]);
    if (!e) return fail("node '" + args[2] + "' not found on domain " + std::to_string(node.domain_id()));
    const NodeInfo info = node_info(*e, listener.endpoints());
    if (json) {
      std::printf(
          "{\"node\":\"%s\",\"publishers\":%s,\"subscribers\":%s,\"service_servers\":%s,\"service_clients\":%s}\n",
          e->fqn.c_str(), json_list(info.publishers).c_str(), json_list(info.subscribers).c_str(),
          json_list(info.service_servers).c_str(), json_list(info.service_clients).c_str());
      return 0;
    }
    std::printf("%s\n", e->fqn.c_str());
    auto section = [](const char* title, const std::vector<std::string>& xs) {
      std::printf("  %s:\n", title);
      for (const auto& x : xs) std::printf("    %s\n", x.c_str());
    };
    section("Subscribers", info.subscribers);
    section("Publishers", info.publishers);
    section("Service Servers", info.service_servers);
    section("Service Clients", info.service_clients);
    return 0;
  }
  // param ...
  need(3, "param list|get|set|describe NODE [NAME [VALUE]]");
  const std::string verb = args[1];
  std::string target = args[2];
  if (target.empty() || target[0] != '/') target = "/" + target;
  auto service = [&](const char* srv) { return target + "/" + srv; };
  namespace srv = rcl_interfaces::srv;
  if (verb == "list") {
    srv::ListParameters_Request req;
    const auto r =
        call<srv::ListParameters_Request, srv::ListParameters_Response>(node, service("list_parameters"), req, wait);
    if (!r) return fail("no parameter services of node '" + target + "' answer");
    if (json) {
      std::printf("{\"node\":\"%s\",\"names\":%s}\n", target.c_str(), json_list(r->result().names()).c_str());
    } else {
      for (const auto& n : r->result().names()) std::printf("  %s\n", n.c_str());
    }
    return 0;
  }
  need(4, "param get|set|describe NODE NAME [VALUE]");
  const std::string name = args[3];
  if (verb == "get") {
    srv::GetParameters_Request req;
    req.names({name});
    const auto r =
        call<srv::GetParameters_Request, srv::GetParameters_Response>(node, service("get_parameters"), req, wait);
    if (!r) return fail("no parameter services of node '" + target + "' answer");
    if (r->values().empty() || r->values()[0].type() == PT::PARAMETER_NOT_SET)
      return fail("parameter '" + name + "' is not set on " + target);
    const auto& v = r->values()[0];
    if (json)
      std::printf("{\"node\":\"%s\",\"name\":\"%s\",%s\n", target.c_str(), name.c_str(),
                  value_json(v).substr(1).c_str());
    else
      std::printf("%s value is: %s\n", parameter_type_name(v.type()).c_str(), parameter_value_text(v).c_str());
    return 0;
  }
  if (verb == "describe") {
    srv::DescribeParameters_Request req;
    req.names({name});
    const auto r = call<srv::DescribeParameters_Request, srv::DescribeParameters_Response>(
        node, service("describe_parameters"), req, wait);
    if (!r) return fail("no parameter services of node '" + target + "' answer");
    if (r->descriptors().empty()) return fail("parameter '" + name + "' is not declared on " + target);
    const auto& d = r->descriptors()[0];
    std::ostringstream range;
    if (!d.floating_point_range().empty())
      range << "[" << d.floating_point_range()[0].from_value() << ", " << d.floating_point_range()[0].to_value() << "]";
    if (!d.integer_range().empty())
      range << "[" << d.integer_range()[0].from_value() << ", " << d.integer_range()[0].to_value() << "]";
    if (json) {
      std::printf(
          "{\"node\":\"%s\",\"name\":\"%s\",\"type\":\"%s\",\"description\":\"%s\",\"constraints\":\"%s\",\"read_"
          "only\":%s,"
          "\"range\":\"%s\"}\n",
          target.c_str(), name.c_str(), parameter_type_name(d.type()).c_str(), json_escape(d.description()).c_str(),
          json_escape(d.additional_constraints()).c_str(), d.read_only() ? "true" : "false", range.str().c_str());
    } else {
      std::printf("Parameter name: %s\n  Type: %s\n  Description: %s\n  Constraints:\n", name.c_str(),
                  parameter_type_name(d.type()).c_str(), d.description().c_str());
      if (d.read_only()) std::printf("    Read only: true\n");
      if (!range.str().empty()) std::printf("    Range: %s\n", range.str().c_str());
      if (!d.additional_constraints().empty()) std::printf("    %s\n", d.additional_constraints().c_str());
    }
    return 0;
  }
  if (verb == "set") {
    need(5, "param set NODE NAME VALUE");
    srv::SetParameters_Request req;
    rcl_interfaces::msg::Parameter p;
    p.name(name);
    p.value(parse_value(args[4]));
    req.parameters({p});
    const auto r =
        call<srv::SetParameters_Request, srv::SetParameters_Response>(node, service("set_parameters"), req, wait);
    if (!r) return fail("no parameter services of node '" + target + "' answer");
    const bool ok = !r->results().empty() && r->results()[0].successful();
    const std::string reason = r->results().empty() ? "no result" : r->results()[0].reason();
    if (json)
      std::printf("{\"node\":\"%s\",\"name\":\"%s\",\"successful\":%s,\"reason\":\"%s\"}\n", target.c_str(),
                  name.c_str(), ok ? "true" : "false", json_escape(reason).c_str());
    else if (ok)
      std::printf("Set parameter successful\n");
    else
      std::printf("Setting parameter failed: %s\n", reason.c_str());
    return ok ? 0 : 1;
  }
  throw std::invalid_argument("unknown 'param' command '" + verb + "' (list, get, set, describe)");
}

}  // namespace bilateral::dds
