// A Node is one DDS participant created from a named XML profile, with typed publishers and
// subscribers on ROS 2-named topics. Each component process owns exactly one Node.
#pragma once
#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "bilateral_dds/qos.hpp"
#include "bilateral_dds/security.hpp"
#include "bilateral_dds/ros_graph.hpp"

namespace bilateral::dds {

/// Any failure to set up DDS (profile, domain, type, topic, endpoint). Executables print
/// what() and exit non-zero: no component ever runs on a fallback configuration.
class DdsSetupError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Thrown by Node's constructor under --check: the component loaded and validated everything it
/// reads before it would join DDS; run_component turns this into exit 0.
struct CheckOnlyDone {};

struct NodeOptions {
  std::string name;  // participant name, e.g. "path_generator"
  std::string profile = "localhost";
  std::string profiles_file;  // "" = $BILATERAL_DDS_PROFILES or the installed default
  int domain_id = -1;         // -1 = $ROS_DOMAIN_ID or 0
  std::string ns;             // ROS namespace prepended to every topic
  QosTiming timing;
  std::string stats_file;   // "" = none; else the exit statistics are written here (JSON)
  bool check_only = false;  // --check: validate the configuration, then stop before DDS
  // Bound on the wait of a reliable writer for its readers' acknowledgements when it is
  // destroyed, so a clean exit loses nothing a live reader was matched for.
  std::chrono::milliseconds ack_timeout{2000};
  // Told of every participant, reader and writer discovered (tools that show the graph); none
  // of its data callbacks are used.
  eprosima::fastdds::dds::DomainParticipantListener* discovery_listener = nullptr;
  // DDS Security (security.hpp): --secure KEYSTORE, --identity ENCLAVE, --secure-encrypt, or
  // ROS 2's ROS_SECURITY_* environment.
  SecurityOptions security;
};

/// Fast DDS's delivery between participants of one process (default: on). Call before the
/// first participant. Several components in one process (bilateral_container) turn it off by
/// default: Fast DDS 2.9 can deadlock two participants of one process on their liveliness
/// announcements (an ABBA between their PDP mutexes, eProsima/Fast-DDS pull request 3115, fixed
/// after 2.9); they then talk over loopback as separate processes do.
void set_intraprocess_delivery(bool enabled);

/// A participant name as a valid ROS 2 node name (letters, digits, '_'; not starting with a digit).
std::string ros_node_name(const std::string& participant_name);

/// The installed default profiles file (config/dds/profiles.xml).
std::string default_profiles_file();
/// Resolves the domain: explicit value if >= 0, else $ROS_DOMAIN_ID, else 0. Valid: 0..232.
int resolve_domain_id(int requested);

/// Counters of the DDS status events every endpoint reports (also logged when they happen).
struct EndpointCounters {
  std::atomic<uint64_t> matched{0};  // currently matched remote endpoints
  std::atomic<uint64_t> incompatible_qos{0};
  std::atomic<uint64_t> deadline_missed{0};
  std::atomic<uint64_t> liveliness_lost{0};     // writer side: we failed to assert liveliness
  std::atomic<uint64_t> liveliness_changed{0};  // reader side: a writer became alive/not alive
  std::atomic<uint64_t> alive_writers{0};
  std::atomic<uint64_t> samples{0};   // written or received
  std::atomic<uint64_t> rejected{0};  // received samples failing validation
  std::atomic<int> last_incompatible_policy{-1};
  // Reader side: samples skipped in a writer's sequence numbers after its first received one.
  std::atomic<uint64_t> lost{0};
  std::atomic<uint64_t> writers_seen{0};  // distinct writers a sample was received from
  // Writer side: 1 when the acknowledgement wait at destruction ran out (a reader may miss data).
  std::atomic<uint64_t> unacknowledged{0};
};

/// The final counts of one endpoint, kept by its Node for the exit statistics.
struct EndpointRecord {
  std::string topic;  // ROS name
  bool writer = false;
  bool reliable = false;
  uint64_t samples = 0, rejected = 0, lost = 0, writers_seen = 0, unacknowledged = 0;
};

class Node {
 public:
  explicit Node(NodeOptions options);  // throws DdsSetupError
  ~Node();
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  const NodeOptions& options() const { return options_; }
  const std::string& name() const { return options_.name; }
  int domain_id() const { return domain_id_; }
  eprosima::fastdds::dds::DomainParticipant* participant() const { return participant_; }
  eprosima::fastdds::dds::Publisher* dds_publisher() const { return publisher_; }
  eprosima::fastdds::dds::Subscriber* dds_subscriber() const { return subscriber_; }

  /// The ROS 2 node this participant is (namespace "/" or "/ns", name: the participant name
  /// made a valid ROS 2 node name), as ros_discovery_info announces it.
  const std::string& ros_namespace() const { return ros_namespace_; }
  /// Whether the participant runs with DDS Security (an enclave of a keystore).
  bool secured() const { return secured_; }
  const std::string& ros_node_name() const { return ros_node_name_; }
  /// Every reader and writer of this node is announced on ros_discovery_info (the publishers,
  /// subscribers and services register themselves).
  void add_entity(const eprosima::fastrtps::rtps::GUID_t& guid, bool reader);
  void remove_entity(const eprosima::fastrtps::rtps::GUID_t& guid);
  const GraphAnnouncer& graph() const { return *graph_; }
  /// A topic by its full DDS name (services: "rq/..."/"rr/..."; the graph topic), type registered once.
  eprosima::fastdds::dds::Topic* raw_topic(const std::string& dds_name, eprosima::fastdds::dds::TypeSupport type);

  /// Full DDS name ("rt/ns/topic") of a ROS topic name.
  std::string dds_topic(const std::string& ros_topic) const;
  /// Registers the type (once) and returns the topic (created once per name).
  eprosima::fastdds::dds::Topic* topic(const std::string& ros_topic, eprosima::fastdds::dds::TypeSupport type);

  /// Called by a Publisher/Subscriber when it is destroyed: its counts join the exit statistics.
  void record_endpoint(EndpointRecord r);
  /// A JSON value the component adds to its exit statistics under `key` (e.g. a driver's device
  /// counters, "device": {...}); set again to update it.
  void set_exit_stat(const std::string& key, const std::string& json_value);
  /// The exit statistics as one JSON object: {"node":..., "written":{topic:{...}}, "received":{...}}.
  /// Counts of endpoints on the same topic are summed.
  std::string exit_stats_json() const;

 private:
  NodeOptions options_;
  int domain_id_ = 0;
  bool secured_ = false;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::string ros_namespace_, ros_node_name_;
  std::unique_ptr<GraphAnnouncer> graph_;
  mutable std::mutex mutex_;
  std::vector<EndpointRecord> records_;
  std::vector<std::pair<std::string, std::string>> extra_stats_;
  // When the participant was made: the exit statistics' uptime (CPU load = cpu_s / uptime_s).
  std::chrono::steady_clock::time_point created_ = std::chrono::steady_clock::now();
};

}  // namespace bilateral::dds
