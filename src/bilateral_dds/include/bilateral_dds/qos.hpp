// Named QoS presets for the classes of the topic contract (docs/dds.md), so every component
// and tool agrees on them. Compatible with the ROS 2 profiles a Jazzy tool would use:
// a ROS 2 "sensor_data" reader matches StateStream/CommandStream; a "latched" reader
// (reliable, transient-local) matches Latched.
#pragma once
#include <chrono>
#include <string>

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "bilateral_dds/qos_class.hpp"

namespace bilateral::dds {

struct QosTiming {
  // Deadline of the stream classes. Readers request what writers offer (offered <= requested).
  std::chrono::milliseconds state_deadline{100};
  std::chrono::milliseconds command_deadline{200};
  // Liveliness lease of state streams: a silent writer is reported after this.
  std::chrono::milliseconds liveliness_lease{1000};
  // Readers request a deadline only when asked: a reader deadline is incompatible with every
  // writer that offers none (e.g. `ros2 topic pub`), so components detect stale streams with
  // their own injected-time watchdogs instead, and writers always offer their deadline.
  bool reader_deadlines = false;
  // Heartbeat of reliable writers: late joiners get latched samples within this, and after a link
  // outage reliable events flow again within it plus the address resolution's ~0.1 s (measured
  // between two test hosts with sends that do not block: 0.16 s; 0.21 s with 100 ms, over the
  // 0.2 s goal; 2.2 s with Fast DDS's default 3 s: tests/network/link_outage.sh).
  std::chrono::milliseconds heartbeat{50};
};

eprosima::fastdds::dds::DataWriterQos writer_qos(QosClass q, const QosTiming& t = QosTiming{});
eprosima::fastdds::dds::DataReaderQos reader_qos(QosClass q, const QosTiming& t = QosTiming{});

/// What a writer of this class offers, in the YAML form rosbag2 (Jazzy) stores as a channel's
/// offered_qos_profiles: read from writer_qos() itself, so a recording says what was offered.
std::string offered_qos_yaml(QosClass q, const QosTiming& t = QosTiming{});

}  // namespace bilateral::dds
