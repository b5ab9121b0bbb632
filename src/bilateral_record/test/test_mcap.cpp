// The MCAP writer against its reader and the spec's rules: magic at both ends, CRCs (chunk,
// data section, summary), message and chunk indexes, statistics, truncation and corruption.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "bilateral_mcap/mcap.hpp"
#include <unistd.h>

#include <filesystem>

namespace mcap = bilateral::mcap;

namespace {
std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
void spit(const std::string& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }

std::string write_sample(std::size_t chunk_size, int messages) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("bilateral_test_mcap_" + std::to_string(getpid()) + ".mcap")).string();
  mcap::WriterOptions o;
  o.chunk_size = chunk_size;
  mcap::Writer w(path, o);
  const auto s = w.add_schema("std_msgs/msg/Header", "ros2msg", "builtin_interfaces/Time stamp\nstring frame_id\n");
  const auto a = w.add_channel(s, "/a", "cdr", {{"offered_qos_profiles", "- depth: 1\n"}});
  const auto b = w.add_channel(s, "/b", "cdr", {});
  for (int k = 0; k < messages; ++k) {
    mcap::Message m;
    m.channel_id = k % 3 == 0 ? b : a;
    m.sequence = k;
    m.log_time = 1000 + k;
    m.publish_time = 500 + k;
    m.data = {0, 1, 0, 0, static_cast<uint8_t>(k), static_cast<uint8_t>(k >> 8)};
    w.write(m);
  }
  w.close();
  return path;
}
}  // namespace

TEST(Mcap, Crc32MatchesTheStandardCheckValue) {
  const std::string s = "123456789";
  EXPECT_EQ(mcap::crc32(reinterpret_cast<const uint8_t*>(s.data()), s.size()), 0xCBF43926u);
  // Chaining equals one pass.
  const uint32_t part = mcap::crc32(reinterpret_cast<const uint8_t*>(s.data()), 4);
  EXPECT_EQ(mcap::crc32(reinterpret_cast<const uint8_t*>(s.data()) + 4, 5, part), 0xCBF43926u);
}

TEST(Mcap, RoundTripWithChunksIndexesAndSummary) {
  const std::string path = write_sample(200, 100);
  const std::string bytes = slurp(path);
  const std::string magic("\x89MCAP0\r\n", 8);
  EXPECT_EQ(bytes.substr(0, 8), magic);
  EXPECT_EQ(bytes.substr(bytes.size() - 8), magic);
  const auto r = mcap::read_file(path);
  ASSERT_TRUE(r.complete) << r.error;
  EXPECT_TRUE(r.has_summary);
  ASSERT_EQ(r.messages.size(), 100u);
  EXPECT_EQ(r.statistics_message_count, 100u);
  EXPECT_GT(r.chunk_count, 5u) << "200-byte chunks: many";
  EXPECT_EQ(r.chunk_index_count, r.chunk_count);
  ASSERT_EQ(r.schemas.size(), 1u);
  EXPECT_EQ(r.schemas[0].name, "std_msgs/msg/Header");
  EXPECT_EQ(r.schemas[0].encoding, "ros2msg");
  ASSERT_EQ(r.channels.size(), 2u);
  const auto& a = r.channels[0].topic == "/a" ? r.channels[0] : r.channels[1];
  EXPECT_EQ(a.topic, "/a");
  EXPECT_EQ(a.message_encoding, "cdr");
  EXPECT_EQ(a.metadata.at("offered_qos_profiles"), "- depth: 1\n");
  for (int k = 0; k < 100; ++k) {
    EXPECT_EQ(r.messages[k].sequence, static_cast<uint32_t>(k));
    EXPECT_EQ(r.messages[k].log_time, 1000u + k);
    EXPECT_EQ(r.messages[k].publish_time, 500u + k);
    EXPECT_EQ(r.messages[k].data[4], static_cast<uint8_t>(k));
  }
}

TEST(Mcap, CorruptionIsDetectedByTheCrcs) {
  const std::string path = write_sample(1 << 20, 10);  // one chunk
  std::string bytes = slurp(path);
  const std::size_t inside_chunk = bytes.find(std::string("/a"));
  ASSERT_NE(inside_chunk, std::string::npos);
  bytes[inside_chunk + 1] ^= 0x20;  // "/a" -> "/A" inside the chunk's channel record
  spit(path, bytes);
  const auto r = mcap::read_file(path);
  EXPECT_FALSE(r.complete);
  EXPECT_EQ(r.error, "chunk CRC mismatch");
}

TEST(Mcap, TruncatedFileIsReadableUpToItsLastCompleteChunk) {
  const std::string path = write_sample(300, 60);
  const auto full = mcap::read_file(path);
  ASSERT_TRUE(full.complete);
  std::string bytes = slurp(path);
  spit(path, bytes.substr(0, bytes.size() / 2));  // killed mid-write
  const auto r = mcap::read_file(path);
  EXPECT_FALSE(r.complete);
  EXPECT_NE(r.error.find("file ends inside"), std::string::npos) << r.error;
  EXPECT_GT(r.messages.size(), 10u);
  EXPECT_LT(r.messages.size(), 60u);
  for (std::size_t k = 0; k < r.messages.size(); ++k) EXPECT_EQ(r.messages[k].sequence, k) << "a prefix, in order";
}
