// A minimal MCAP (mcap.dev/spec, major version 0) writer and reader, written from the public
// specification: uncompressed chunks with message indexes, a summary section (schemas,
// channels, statistics, chunk indexes) with summary offsets, and every CRC filled (chunk,
// data section, summary), so files are seekable by Foxglove and `ros2 bag` (profile "ros2").
// No DDS, no clock: timestamps are given by the caller.
#pragma once
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace bilateral::mcap {

uint32_t crc32(const uint8_t* data, std::size_t size, uint32_t crc = 0);

struct Schema {
  uint16_t id = 0;
  std::string name;      // e.g. "nav_msgs/msg/Path"
  std::string encoding;  // "ros2msg"
  std::string data;      // the .msg text with its dependencies
};

struct Channel {
  uint16_t id = 0;
  uint16_t schema_id = 0;
  std::string topic;             // e.g. "/uav/path"
  std::string message_encoding;  // "cdr"
  std::map<std::string, std::string> metadata;
};

struct Message {
  uint16_t channel_id = 0;
  uint32_t sequence = 0;
  uint64_t log_time = 0;      // ns
  uint64_t publish_time = 0;  // ns
  std::vector<uint8_t> data;  // CDR payload with its 4-byte encapsulation header
};

struct WriterOptions {
  std::string profile = "ros2";
  std::string library = "bilateral_record";
  std::size_t chunk_size = 256 * 1024;  // bytes of records before a chunk is closed
};

/// Writes one MCAP file. Every closed chunk is flushed to disk, so a killed process leaves a
/// file that is readable up to its last complete chunk.
class Writer {
 public:
  /// Opens (truncates) path; throws std::runtime_error naming it on failure.
  Writer(const std::string& path, WriterOptions options = {});
  ~Writer();
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  uint16_t add_schema(const std::string& name, const std::string& encoding, const std::string& data);
  uint16_t add_channel(uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                       const std::map<std::string, std::string>& metadata);
  void write(const Message& m);
  /// Closes the current chunk now (e.g. on a time limit).
  void flush_chunk();
  /// Writes the data end, summary and footer. Idempotent; also called by the destructor.
  void close();
  uint64_t bytes_written() const { return offset_; }
  uint64_t message_count() const { return message_count_; }

 private:
  struct ChunkIndex {
    uint64_t start_time, end_time, chunk_offset, chunk_length;
    std::map<uint16_t, uint64_t> index_offsets;
    uint64_t index_length, uncompressed_size;
  };
  void out(const std::vector<uint8_t>& bytes, bool data_crc = true);

  std::FILE* f_ = nullptr;
  std::string path_;
  WriterOptions o_;
  uint64_t offset_ = 0;
  uint32_t data_crc_ = 0;
  std::vector<Schema> schemas_;
  std::vector<Channel> channels_;
  std::vector<bool> schema_in_chunk_, channel_in_chunk_;
  // Current chunk.
  std::vector<uint8_t> chunk_;
  uint64_t chunk_start_ = UINT64_MAX, chunk_end_ = 0;
  std::map<uint16_t, std::vector<std::pair<uint64_t, uint64_t>>> chunk_index_;  // channel -> (log_time, offset)
  std::vector<ChunkIndex> chunks_;
  // Statistics.
  uint64_t message_count_ = 0, first_time_ = UINT64_MAX, last_time_ = 0;
  std::map<uint16_t, uint64_t> per_channel_;
  bool closed_ = false;
};

struct ReadResult {
  std::vector<Schema> schemas;
  std::vector<Channel> channels;
  std::vector<Message> messages;  // in file order
  bool complete = false;          // footer and trailing magic present, all CRCs checked
  bool has_summary = false;
  uint64_t chunk_count = 0;
  uint64_t chunk_index_count = 0;
  uint64_t statistics_message_count = 0;
  std::string error;  // why reading stopped early ("" if complete)
};

/// Reads a whole file: verifies magic, every CRC, the chunk indexes against the chunks and the
/// message indexes against the messages. A truncated file yields every message of its
/// complete chunks with complete = false and the reason in error.
ReadResult read_file(const std::string& path);

}  // namespace bilateral::mcap
