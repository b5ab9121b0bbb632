// What makes a participant a ROS 2 node to the ROS 2 tools (`ros2 node list`, `ros2 node info`,
// rqt_graph): every ROS 2 participant publishes rmw_dds_common/msg/ParticipantEntitiesInfo on the
// DDS topic "ros_discovery_info" (no "rt/" prefix; reliable, transient-local, keep-last 1),
// naming its node(s) with the GUIDs of their readers and writers, again whenever an endpoint is
// added or removed (rmw_fastrtps and rmw_dds_common, Jazzy: the Gid is the 16-byte RTPS GUID).
// One GraphAnnouncer per Node; the Node's publishers, subscribers and services register their
// endpoints with it.
#pragma once
#include <mutex>
#include <string>
#include <vector>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/rtps/common/Guid.h>

#include "bilateral_dds/qos.hpp"
#include "rmw_dds_common/msg/ParticipantEntitiesInfo.h"

namespace bilateral::dds {

inline constexpr const char* kRosDiscoveryTopic = "ros_discovery_info";

/// The Jazzy Gid of an RTPS GUID: prefix (12 bytes) then entity id (4 bytes).
rmw_dds_common::msg::Gid to_gid(const eprosima::fastrtps::rtps::GUID_t& guid);

class GraphAnnouncer {
 public:
  /// node_namespace "/" or "/uav1"; node_name a ROS 2 node name.
  GraphAnnouncer(eprosima::fastdds::dds::DomainParticipant* participant, eprosima::fastdds::dds::Publisher* publisher,
                 std::string node_namespace, std::string node_name, const QosTiming& timing);
  ~GraphAnnouncer();
  GraphAnnouncer(const GraphAnnouncer&) = delete;
  GraphAnnouncer& operator=(const GraphAnnouncer&) = delete;

  void add(const eprosima::fastrtps::rtps::GUID_t& guid, bool reader);
  void remove(const eprosima::fastrtps::rtps::GUID_t& guid);
  /// The sample as it was last published (for tests and `bilateral_topic node info`).
  rmw_dds_common::msg::ParticipantEntitiesInfo current() const;
  uint64_t announcements() const;

 private:
  rmw_dds_common::msg::ParticipantEntitiesInfo make() const;  // with mutex_ held
  void announce();                                            // with mutex_ held
  eprosima::fastdds::dds::DomainParticipant* participant_;
  eprosima::fastdds::dds::Publisher* publisher_;
  eprosima::fastdds::dds::Topic* topic_ = nullptr;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  std::string ns_, name_;
  mutable std::mutex mutex_;
  std::vector<eprosima::fastrtps::rtps::GUID_t> readers_, writers_;
  uint64_t announcements_ = 0;
};

}  // namespace bilateral::dds
