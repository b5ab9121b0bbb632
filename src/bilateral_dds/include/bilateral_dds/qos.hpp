// Named QoS presets for the classes of the topic contract (docs/dds.md), so every component
// and tool agrees on them. Compatible with the ROS 2 profiles a Jazzy tool would use:
// a ROS 2 "sensor_data" reader matches StateStream/CommandStream; a "latched" reader
// (reliable, transient-local) matches Latched.
#pragma once
#include <chrono>
#include <string>

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

namespace bilateral::dds {

enum class QosClass {
  StateStream,    // 100 Hz state: best-effort, volatile, keep-last 1, deadline, liveliness
  CommandStream,  // 50 Hz setpoints/cmd_vel: best-effort, volatile, keep-last 1, deadline
  Latched,        // map/target/path/r_s: reliable, transient-local, keep-last 1, fast heartbeat
  Event,          // warnings/haptic cues: reliable, volatile, keep-last 32
  EventKeepAll,   // gestures: reliable, volatile, keep-all bounded to 256 samples
};

const char* to_string(QosClass q);
/// Reliable classes: every sample a matched reader misses is a loss, not an expected drop.
bool is_reliable(QosClass q);
/// Parses "state", "command", "latched", "event", "event_keep_all"; throws std::invalid_argument.
QosClass qos_class_from_string(const std::string& name);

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
  // Heartbeat of reliable writers: late joiners get latched samples within this (docs/platform_notes.md).
  std::chrono::milliseconds heartbeat{200};
};

eprosima::fastdds::dds::DataWriterQos writer_qos(QosClass q, const QosTiming& t = QosTiming{});
eprosima::fastdds::dds::DataReaderQos reader_qos(QosClass q, const QosTiming& t = QosTiming{});

/// What a writer of this class offers, in the YAML form rosbag2 (Jazzy) stores as a channel's
/// offered_qos_profiles: read from writer_qos() itself, so a recording says what was offered.
std::string offered_qos_yaml(QosClass q, const QosTiming& t = QosTiming{});

}  // namespace bilateral::dds
