#include "bilateral_dds/ros_graph.hpp"

#include <algorithm>
#include <cstring>

#include "bilateral_dds/log.hpp"
#include "bilateral_dds/node.hpp"
#include "rmw_dds_common/msg/ParticipantEntitiesInfoPubSubTypes.h"

namespace bilateral::dds {
namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::GUID_t;

rmw_dds_common::msg::Gid to_gid(const GUID_t& guid) {
  rmw_dds_common::msg::Gid g;
  std::array<uint8_t, 16> data{};
  std::memcpy(data.data(), guid.guidPrefix.value, 12);
  std::memcpy(data.data() + 12, guid.entityId.value, 4);
  g.data(data);
  return g;
}

GraphAnnouncer::GraphAnnouncer(fdds::DomainParticipant* participant, fdds::Publisher* publisher,
                               std::string node_namespace, std::string node_name, const QosTiming& timing)
    : participant_(participant), publisher_(publisher), ns_(std::move(node_namespace)), name_(std::move(node_name)) {
  fdds::TypeSupport type(new rmw_dds_common::msg::ParticipantEntitiesInfoPubSubType());
  if (participant_->find_type(type.get_type_name()).empty() &&
      type.register_type(participant_) != ReturnCode_t::RETCODE_OK)
    throw DdsSetupError("cannot register type '" + type.get_type_name() + "'");
  topic_ = participant_->create_topic(kRosDiscoveryTopic, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  if (topic_ == nullptr) throw DdsSetupError(std::string("cannot create topic '") + kRosDiscoveryTopic + "'");
  // Latched: reliable, transient-local, keep-last 1 (with the contract's short heartbeat, so a
  // ROS 2 tool that starts later gets it at discovery).
  writer_ = publisher_->create_datawriter(topic_, writer_qos(QosClass::Latched, timing));
  if (writer_ == nullptr) throw DdsSetupError(std::string("cannot create writer on '") + kRosDiscoveryTopic + "'");
  std::lock_guard<std::mutex> l(mutex_);
  announce();
}

GraphAnnouncer::~GraphAnnouncer() {
  if (writer_ != nullptr) publisher_->delete_datawriter(writer_);
  if (topic_ != nullptr) participant_->delete_topic(topic_);
}

void GraphAnnouncer::add(const GUID_t& guid, bool reader) {
  std::lock_guard<std::mutex> l(mutex_);
  (reader ? readers_ : writers_).push_back(guid);
  announce();
}

void GraphAnnouncer::remove(const GUID_t& guid) {
  std::lock_guard<std::mutex> l(mutex_);
  for (auto* list : {&readers_, &writers_}) list->erase(std::remove(list->begin(), list->end(), guid), list->end());
  announce();
}

rmw_dds_common::msg::ParticipantEntitiesInfo GraphAnnouncer::make() const {
  rmw_dds_common::msg::ParticipantEntitiesInfo info;
  info.gid(to_gid(participant_->guid()));
  rmw_dds_common::msg::NodeEntitiesInfo node;
  node.node_namespace(ns_);
  node.node_name(name_);
  for (const auto& g : readers_) node.reader_gid_seq().push_back(to_gid(g));
  for (const auto& g : writers_) node.writer_gid_seq().push_back(to_gid(g));
  info.node_entities_info_seq().push_back(node);
  return info;
}

rmw_dds_common::msg::ParticipantEntitiesInfo GraphAnnouncer::current() const {
  std::lock_guard<std::mutex> l(mutex_);
  return make();
}

uint64_t GraphAnnouncer::announcements() const {
  std::lock_guard<std::mutex> l(mutex_);
  return announcements_;
}

void GraphAnnouncer::announce() {
  auto info = make();
  if (!writer_->write(&info)) {
    LOG_WARN("cannot publish " << kRosDiscoveryTopic << " for node " << ns_ << (ns_ == "/" ? "" : "/") << name_);
    return;
  }
  ++announcements_;
}

}  // namespace bilateral::dds
