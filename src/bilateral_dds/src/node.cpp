#include "bilateral_dds/node.hpp"

#include <mutex>
#include <sys/resource.h>
#include <set>

#include <fastrtps/attributes/LibrarySettingsAttributes.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include "bilateral_dds/contract.hpp"
#include "bilateral_dds/log.hpp"

#ifndef BILATERAL_DDS_DEFAULT_PROFILES
#define BILATERAL_DDS_DEFAULT_PROFILES "config/dds/profiles.xml"
#endif

namespace bilateral::dds {
namespace fdds = eprosima::fastdds::dds;

namespace {
std::mutex& factory_mutex() {
  static std::mutex m;
  return m;
}
}  // namespace

void set_intraprocess_delivery(bool enabled) {
  eprosima::fastrtps::LibrarySettingsAttributes att;
  att.intraprocess_delivery = enabled ? eprosima::fastrtps::INTRAPROCESS_FULL : eprosima::fastrtps::INTRAPROCESS_OFF;
  eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(att);
}

std::string default_profiles_file() {
  const char* env = std::getenv("BILATERAL_DDS_PROFILES");
  if (env != nullptr && *env != '\0') return env;
  return BILATERAL_DDS_DEFAULT_PROFILES;
}

int resolve_domain_id(int requested) {
  std::string source = "--domain";
  std::string text = std::to_string(requested);
  if (requested < 0) {
    const char* env = std::getenv("ROS_DOMAIN_ID");
    if (env == nullptr || *env == '\0') return 0;
    source = "ROS_DOMAIN_ID";
    text = env;
  }
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  // DDS allows 0..232 with the default port mapping (7400 + 250 * domain must fit in 16 bits).
  if (end == text.c_str() || *end != '\0' || v < 0 || v > 232) {
    throw DdsSetupError("invalid domain id '" + text + "' from " + source +
                        ": expected an integer in 0..232 (ROS 2 recommends 0..101)");
  }
  return static_cast<int>(v);
}

Node::Node(NodeOptions options) : options_(std::move(options)) {
  options_.ns = normalize_namespace(options_.ns);
  domain_id_ = resolve_domain_id(options_.domain_id);
  const std::string file = options_.profiles_file.empty() ? default_profiles_file() : options_.profiles_file;
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  // The whole use of the factory is serialised per process: in Fast DDS 2.9 the first
  // create_participant() loads the default profiles and rewrites the factory's default
  // participant QoS without a lock, while get_participant_qos_from_profile() copies that QoS
  // (fixed later upstream with a mutex in load_profiles). One participant per process never
  // meets it; several participants started at once by bilateral_container can.
  std::lock_guard<std::mutex> factory_lock(factory_mutex());
  // Fast DDS only logs a bad profile and falls back to multicast defaults (docs/platform_notes.md, trap 1):
  // load explicitly and refuse to start on any failure. Once per file and process: several
  // participants in one process (bilateral_container) share the loaded profiles, and a second
  // load of the same file only makes Fast DDS log every profile as a duplicate.
  {
    static std::set<std::string> loaded;  // guarded by factory_mutex()
    if (loaded.count(file) == 0) {
      factory->load_profiles();  // the default profiles first, under the lock (see above)
      if (factory->load_XML_profiles_file(file) != ReturnCode_t::RETCODE_OK) {
        throw DdsSetupError("cannot load DDS profiles file '" + file +
                            "' (missing, unreadable or not valid Fast DDS XML); refusing to start");
      }
      loaded.insert(file);
    }
  }
  fdds::DomainParticipantQos pqos;
  if (factory->get_participant_qos_from_profile(options_.profile, pqos) != ReturnCode_t::RETCODE_OK) {
    throw DdsSetupError("DDS profile '" + options_.profile + "' is not defined in '" + file +
                        "' (profiles there: localhost, localhost_shm, lan, discovery_client, static_peers)");
  }
  // DDS Security: the enclave's own files checked before the participant exists, so a bad file
  // is named with its reason (Fast DDS only says "initialization error").
  const ResolvedSecurity security = resolve_security(options_.security, options_.name);
  std::string enclave = "/";
  if (security.enabled) {
    const std::string why = verify_enclave(security);
    if (!why.empty() && !security.permissive)
      throw DdsSetupError("DDS Security: " + why + "; refusing to start (enclave " + security.enclave + ")");
    if (why.empty()) {
      apply_security(security, pqos);
      enclave = security.enclave;
    } else {
      LOG_WARN("DDS Security: " << why << "; ROS_SECURITY_STRATEGY=Permissive: running unsecured");
    }
  }
  if (options_.check_only) {      // the profile and the domain are valid: stop before joining DDS
    options_.stats_file.clear();  // nothing ran: no statistics
    throw CheckOnlyDone{};
  }
  pqos.name(options_.name);
  // As every ROS 2 participant does (rmw_fastrtps): its security enclave in the USER_DATA, "/"
  // without DDS Security; the ROS 2 graph cache registers the participant from it.
  const std::string user_data = "enclave=" + enclave + ";";
  pqos.user_data().data_vec(std::vector<eprosima::fastrtps::rtps::octet>(user_data.begin(), user_data.end()));
  participant_ = factory->create_participant(static_cast<fdds::DomainId_t>(domain_id_), pqos,
                                             options_.discovery_listener, fdds::StatusMask::none());
  if (participant_ == nullptr) {
    throw DdsSetupError("cannot create DDS participant '" + options_.name + "' with profile '" + options_.profile +
                        "' on domain " + std::to_string(domain_id_) +
                        (enclave != "/" ? " (DDS Security refused the enclave " + enclave +
                                              ": the governance of the other participants must be the same)"
                                        : ""));
  }
  secured_ = enclave != "/";
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    throw DdsSetupError("cannot create DDS publisher/subscriber for '" + options_.name + "'");
  }
  ros_namespace_ = options_.ns.empty() ? "/" : options_.ns;
  ros_node_name_ = bilateral::dds::ros_node_name(options_.name);
  graph_ = std::make_unique<GraphAnnouncer>(participant_, publisher_, ros_namespace_, ros_node_name_, options_.timing);
  LOG_DEBUG("participant '" << options_.name << "' on domain " << domain_id_ << ", profile '" << options_.profile
                            << "'");
}

std::string ros_node_name(const std::string& participant_name) {
  std::string n;
  for (char c : participant_name) n += (std::isalnum(static_cast<unsigned char>(c)) || c == '_') ? c : '_';
  if (n.empty() || std::isdigit(static_cast<unsigned char>(n[0]))) n = "n" + n;
  return n;
}

void Node::add_entity(const eprosima::fastrtps::rtps::GUID_t& guid, bool reader) { graph_->add(guid, reader); }
void Node::remove_entity(const eprosima::fastrtps::rtps::GUID_t& guid) { graph_->remove(guid); }

fdds::Topic* Node::raw_topic(const std::string& name, fdds::TypeSupport type) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string type_name = type.get_type_name();
  if (participant_->find_type(type_name).empty() && type.register_type(participant_) != ReturnCode_t::RETCODE_OK)
    throw DdsSetupError("cannot register type '" + type_name + "'");
  if (auto* desc = participant_->lookup_topicdescription(name)) {
    if (desc->get_type_name() != type_name)
      throw DdsSetupError("topic '" + name + "' already used with type '" + desc->get_type_name() + "'");
    return static_cast<fdds::Topic*>(desc);
  }
  fdds::Topic* t = participant_->create_topic(name, type_name, fdds::TOPIC_QOS_DEFAULT);
  if (t == nullptr) throw DdsSetupError("cannot create topic '" + name + "'");
  return t;
}

Node::~Node() {
  if (!options_.stats_file.empty()) {
    std::ofstream out(options_.stats_file);
    out << exit_stats_json() << "\n";
    if (!out) LOG_WARN("cannot write the exit statistics to '" << options_.stats_file << "'");
  }
  graph_.reset();
  if (participant_ != nullptr) {
    std::lock_guard<std::mutex> factory_lock(factory_mutex());  // see the constructor
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
}

void Node::record_endpoint(EndpointRecord r) {
  std::lock_guard<std::mutex> lock(mutex_);
  records_.push_back(std::move(r));
}

void Node::set_exit_stat(const std::string& key, const std::string& json_value) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto& [k, v] : extra_stats_) {
    if (k == key) {
      v = json_value;
      return;
    }
  }
  extra_stats_.emplace_back(key, json_value);
}

std::string Node::exit_stats_json() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::map<std::string, EndpointRecord> written, received;
  for (const auto& r : records_) {
    auto& sum = (r.writer ? written : received)[r.topic];
    sum.topic = r.topic;
    sum.reliable = r.reliable;
    sum.samples += r.samples;
    sum.rejected += r.rejected;
    sum.lost += r.lost;
    sum.writers_seen += r.writers_seen;
    sum.unacknowledged += r.unacknowledged;
  }
  std::ostringstream os;
  os << "{\"node\":\"" << options_.name << "\",\"written\":{";
  bool first = true;
  for (const auto& [topic, r] : written) {
    os << (first ? "" : ",") << "\"" << topic << "\":{\"reliable\":" << (r.reliable ? "true" : "false")
       << ",\"samples\":" << r.samples << ",\"unacknowledged\":" << r.unacknowledged << "}";
    first = false;
  }
  os << "},\"received\":{";
  first = true;
  for (const auto& [topic, r] : received) {
    os << (first ? "" : ",") << "\"" << topic << "\":{\"reliable\":" << (r.reliable ? "true" : "false")
       << ",\"samples\":" << r.samples << ",\"rejected\":" << r.rejected << ",\"lost\":" << r.lost
       << ",\"writers\":" << r.writers_seen << "}";
    first = false;
  }
  os << "}";
  // The process's CPU time (user + system) and the participant's age: what this component
  // costs its machine (docs/performance.md, scale).
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  const double cpu = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
                     1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
  const double up = std::chrono::duration<double>(std::chrono::steady_clock::now() - created_).count();
  char load[96];
  std::snprintf(load, sizeof load, ",\"cpu_s\":%.3f,\"uptime_s\":%.3f", cpu, up);
  os << load;
  for (const auto& [key, value] : extra_stats_) os << ",\"" << key << "\":" << value;
  os << "}";
  return os.str();
}

std::string Node::dds_topic(const std::string& ros_topic) const { return dds_topic_name(options_.ns, ros_topic); }

fdds::Topic* Node::topic(const std::string& ros_topic, fdds::TypeSupport type) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string name = dds_topic(ros_topic);
  const std::string type_name = type.get_type_name();
  if (participant_->find_type(type_name).empty()) {
    if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
      throw DdsSetupError("cannot register type '" + type_name + "'");
    }
  }
  if (auto* desc = participant_->lookup_topicdescription(name)) {
    if (desc->get_type_name() != type_name) {
      throw DdsSetupError("topic '" + name + "' already used with type '" + desc->get_type_name() + "', not '" +
                          type_name + "'");
    }
    return static_cast<fdds::Topic*>(desc);
  }
  fdds::Topic* t = participant_->create_topic(name, type_name, fdds::TOPIC_QOS_DEFAULT);
  if (t == nullptr) throw DdsSetupError("cannot create topic '" + name + "'");
  return t;
}

}  // namespace bilateral::dds
