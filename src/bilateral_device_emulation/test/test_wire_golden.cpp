// Golden vectors: byte strings written here field by field from the public documents, never
// produced by the project's encoders. Each is read by the driver's parser (bilateral_protocols)
// and written, byte for byte, by the device side the emulators use (bilateral_device_emulation),
// so both are anchored to the documents, not to each other.
//  - NatNet: the frame layout as the NatNet SDK's sample clients read it (PacketClient.cpp and
//    NatNetClient.py: rigid body = id, position, quaternion qx qy qz qw, [< 3.0 markers],
//    mean error, params; 4.1 adds each section's byte size; the suffix's timestamp is a double
//    from 2.7, followed by three u64 stamps from 3.0 and the precision timestamp from 4.1; the
//    frame ends with the int32 end-of-data tag 0 after the frame params, which PacketClient.cpp
//    (UnpackFrameData: "end of data tag"), NatNetClient.py and mocap_optitrack's
//    natnet_messages.cpp ("eod") all read, so it is what Motive sends).
//  - MVN: "MVN real-time network streaming protocol specification" (Xsens MV0305P), 2.4.1
//    header, 2.5.2-2.5.4 types 01/02/03, 2.4.1.3 datagram counter, 2.5.10 point IDs; positions
//    as Xsens's own sample parser reads them (xsens_mvn_sdk datagram.cpp: EULERPOSITIONSCALE =
//    100 for 01 and 03): type 02 in m, types 01 and 03 in cm (the document says cm for all).
//  - Navdata: AR.Drone SDK 2.0 developer guide ch. 7 and navdata_common.h (navdata_demo_t,
//    148 bytes; checksum option 0xFFFF = byte sum of everything before it).
//  - Myo streamer: the thesis's appendix D reply text.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "bilateral_device_emulation/ardrone_device.hpp"
#include "bilateral_device_emulation/mvn_streamer.hpp"
#include "bilateral_device_emulation/myo_streamer_device.hpp"
#include "bilateral_device_emulation/natnet_server.hpp"
#include "bilateral_protocols/ardrone.hpp"
#include "bilateral_protocols/mvn.hpp"
#include "bilateral_protocols/myo_streamer.hpp"
#include "bilateral_protocols/natnet.hpp"

namespace pr = bilateral::protocols;
namespace dev = bilateral::device_side;

namespace {
std::vector<uint8_t> hex(const std::string& s) {
  std::vector<uint8_t> out;
  for (std::size_t i = 0; i < s.size();) {
    if (s[i] == ' ') {
      ++i;
      continue;
    }
    out.push_back(static_cast<uint8_t>(std::strtoul(s.substr(i, 2).c_str(), nullptr, 16)));
    i += 2;
  }
  return out;
}

// The rigid body of every NatNet vector: id 1 at (1, 2, 0.5) m, turned 180 deg about z
// (qx qy qz qw = 0 0 1 0), tracked, mean error 0.
const std::string kBody =
    "01 00 00 00 "                                          // id 1
    "00 00 80 3f  00 00 00 40  00 00 00 3f "                // x 1.0, y 2.0, z 0.5
    "00 00 00 00  00 00 00 00  00 00 80 3f  00 00 00 00 ";  // qx 0, qy 0, qz 1, qw 0
const std::string kStamps30 =                               // three u64 stamps (10 MHz clock, 1.5 s)
    "c0 e1 e4 00 00 00 00 00  e0 2f e5 00 00 00 00 00  f0 56 e5 00 00 00 00 00 ";

const std::vector<uint8_t> kNatNet30 =
    hex("07 00 74 00 "               // NAT_FRAMEOFDATA, payload 116 bytes
        "2a 00 00 00 "               // frame 42
        "00 00 00 00  00 00 00 00 "  // marker sets 0, unlabeled markers 0
        "01 00 00 00 " +
        kBody +                                                // rigid bodies 1
        "00 00 00 00  01 00 "                                  // mean error 0.0, params: tracking valid
        "00 00 00 00  00 00 00 00  00 00 00 00  00 00 00 00 "  // skeletons, labeled, force plates, devices
        "00 00 00 00  00 00 00 00 "                            // timecode, subframe
        "00 00 00 00 00 00 f8 3f " +                           // timestamp 1.5 (double)
        kStamps30 +
        "00 00 "         // frame params
        "00 00 00 00");  // end-of-data tag

const std::vector<uint8_t> kNatNet41 =
    hex("07 00 a0 00 "              // payload 160 bytes
        "2a 00 00 00 "              // frame 42
        "00 00 00 00 00 00 00 00 "  // marker sets: count 0, 0 bytes
        "00 00 00 00 00 00 00 00 "  // unlabeled markers: count 0, 0 bytes
        "01 00 00 00 26 00 00 00 " +
        kBody +  // rigid bodies: count 1, 38 bytes
        "00 00 00 00  01 00 "
        "00 00 00 00 00 00 00 00 "   // skeletons
        "00 00 00 00 00 00 00 00 "   // assets (4.1)
        "00 00 00 00 00 00 00 00 "   // labeled markers
        "00 00 00 00 00 00 00 00 "   // force plates
        "00 00 00 00 00 00 00 00 "   // devices
        "00 00 00 00  00 00 00 00 "  // timecode, subframe
        "00 00 00 00 00 00 f8 3f " +
        kStamps30 +
        "01 00 00 00  00 00 00 00 "  // precision timestamp: 1 s + fraction 0
        "00 00  00 00 00 00");       // frame params, end-of-data tag

const std::vector<uint8_t> kNatNet26 =
    hex("07 00 58 00 "  // payload 88 bytes
        "2a 00 00 00  00 00 00 00  00 00 00 00 "
        "01 00 00 00 " +
        kBody +
        "00 00 00 00 "               // (< 3.0) the body's marker count 0
        "00 00 00 00  01 00 "        // mean error, params
        "00 00 00 00  00 00 00 00 "  // skeletons (2.1), labeled markers (2.3); no force plates before 2.9
        "6f 12 83 3b "               // latency 0.004 s (before 3.0)
        "00 00 00 00  00 00 00 00 "  // timecode, subframe
        "00 00 c0 3f "               // timestamp 1.5 as a float (before 2.7)
        "00 00  00 00 00 00");       // frame params, end-of-data tag

dev::MocapFrame golden_mocap_frame() {
  dev::MocapFrame f;
  f.number = 42;
  f.timestamp_s = 1.5;
  dev::MocapRigidBody b;
  b.id = 1;
  b.x = 1;
  b.y = 2;
  b.z = 0.5f;
  b.qz = 1;
  b.qw = 0;
  b.mean_error_m = 0;
  f.bodies.push_back(b);
  return f;
}

void expect_golden_body(const pr::NatNetFrame& f, bool with_timestamp = true) {
  EXPECT_EQ(f.frame, 42);
  ASSERT_EQ(f.bodies.size(), 1u);
  EXPECT_EQ(f.bodies[0].id, 1);
  EXPECT_FLOAT_EQ(f.bodies[0].x, 1.0f);
  EXPECT_FLOAT_EQ(f.bodies[0].y, 2.0f);
  EXPECT_FLOAT_EQ(f.bodies[0].z, 0.5f);
  EXPECT_FLOAT_EQ(f.bodies[0].qz, 1.0f);
  EXPECT_FLOAT_EQ(f.bodies[0].qw, 0.0f);
  if (!with_timestamp) {  // before 2.6: no timestamp, and no params with the tracking flag
    EXPECT_FALSE(f.has_timestamp);
    return;
  }
  EXPECT_TRUE(f.bodies[0].tracking_valid);
  EXPECT_TRUE(f.has_timestamp);
  EXPECT_DOUBLE_EQ(f.timestamp_s, 1.5);
}
}  // namespace

TEST(NatNetGolden, TheParserReadsTheDocumentedLayoutsOf26And30And41) {
  struct Case {
    const std::vector<uint8_t>* bytes;
    pr::NatNetVersion v;
  };
  for (const Case& c : {Case{&kNatNet26, {2, 6}}, Case{&kNatNet30, {3, 0}}, Case{&kNatNet41, {4, 1}}}) {
    std::string why;
    const auto f = pr::parse_frame(c.bytes->data(), c.bytes->size(), c.v, &why);
    ASSERT_TRUE(f.has_value()) << int(c.v.major) << "." << int(c.v.minor) << ": " << why;
    expect_golden_body(*f);
  }
  // 4.0's suffix is 3.x's (PacketClient.cpp of SDK 4.0 reads no precision timestamp; 4.1 adds
  // it): the 3.0 bytes are a valid 4.0 frame. Mutation checked: the precision timestamp gated
  // at 4.0 (the previous parser) drops every 4.0 frame.
  std::string why;
  const auto f40 = pr::parse_frame(kNatNet30.data(), kNatNet30.size(), {4, 0}, &why);
  ASSERT_TRUE(f40.has_value()) << why;
  expect_golden_body(*f40);
  // A 4.1 stream parsed as 3.0 (the server's version not yet known) is caught, not misread.
  EXPECT_FALSE(pr::parse_frame(kNatNet41.data(), kNatNet41.size(), {3, 0}, &why).has_value());
  EXPECT_FALSE(pr::parse_frame(kNatNet30.data(), kNatNet30.size(), {5, 0}, &why).has_value());
  EXPECT_NE(why.find("NatNet 5.0 is not supported"), std::string::npos) << why;
}

// The SDK's packet description ends the frame at the frame params, the reference clients read
// a 4-byte end-of-data tag after them: the parser accepts both readings, and refuses a tag that
// is not 0 (no known server sends one: a layout error). Mutation checked: a parser demanding the
// frame end at the params (the previous one) drops every golden frame above.
TEST(NatNetGolden, FramesWithAndWithoutTheEndOfDataTagAreBothReadAndANonZeroTagIsRefused) {
  for (const auto* golden : {&kNatNet26, &kNatNet30, &kNatNet41}) {
    const pr::NatNetVersion v = golden == &kNatNet26   ? pr::NatNetVersion{2, 6}
                                : golden == &kNatNet30 ? pr::NatNetVersion{3, 0}
                                                       : pr::NatNetVersion{4, 1};
    std::vector<uint8_t> without(golden->begin(), golden->end() - 4);
    without[2] = static_cast<uint8_t>(without.size() - 4);
    std::string why;
    const auto f = pr::parse_frame(without.data(), without.size(), v, &why);
    ASSERT_TRUE(f.has_value()) << why;
    expect_golden_body(*f);
    std::vector<uint8_t> bad_tag(*golden);
    bad_tag.back() = 0x01;
    EXPECT_FALSE(pr::parse_frame(bad_tag.data(), bad_tag.size(), v, &why).has_value());
    EXPECT_NE(why.find("end-of-data tag"), std::string::npos) << why;
  }
}

// NatNet 4.0: PacketClient.cpp (UnpackFrameSuffixData) reads the precision timestamp from 4.1
// only, the SDK's Python client (NatNetClient.py __unpack_mocap_data) from 4.0. A 4.0 frame laid
// out either way, with and without the end-of-data tag, gives the same pose and stamp; a 3.0
// frame with the 8 extra bytes is still refused. Mutation checked: reading the precision
// timestamp from 4.1 only (the previous parser) refuses the Python layout ("12 bytes after the
// end of the frame").
TEST(NatNetGolden, ANatNet40FrameIsReadAsPacketClientAndAsThePythonClientLayIt) {
  const pr::NatNetVersion v40{4, 0};
  std::vector<uint8_t> packet_client = kNatNet30;  // 4.0 frames are laid out as 3.0's (PacketClient)
  std::vector<uint8_t> python(packet_client.begin(), packet_client.end() - 6);  // before params and tag
  const uint8_t precision[8] = {0x10, 0x00, 0x00, 0x00, 0x20, 0x00, 0x00, 0x00};
  python.insert(python.end(), precision, precision + 8);
  python.insert(python.end(), packet_client.end() - 6, packet_client.end());
  python[2] = static_cast<uint8_t>(python.size() - 4);
  std::vector<uint8_t> python_no_tag(python.begin(), python.end() - 4);
  python_no_tag[2] = static_cast<uint8_t>(python_no_tag.size() - 4);
  for (const auto* bytes : {&packet_client, &python, &python_no_tag}) {
    std::string why;
    const auto f = pr::parse_frame(bytes->data(), bytes->size(), v40, &why);
    ASSERT_TRUE(f.has_value()) << bytes->size() << " bytes: " << why;
    expect_golden_body(*f);
  }
  std::string why;
  EXPECT_FALSE(pr::parse_frame(python.data(), python.size(), pr::NatNetVersion{3, 0}, &why).has_value())
      << "3.x has no precision timestamp";
}

TEST(NatNetGolden, TheEmulatorsServerWritesTheSameBytes) {
  const auto f = golden_mocap_frame();
  EXPECT_EQ(dev::natnet_frame(f, 3, 0), kNatNet30);
  EXPECT_EQ(dev::natnet_frame(f, 4, 1), kNatNet41);
  EXPECT_EQ(dev::natnet_frame(f, 2, 6), kNatNet26);
  EXPECT_EQ(dev::natnet_frame(f, 4, 0), kNatNet30) << "4.0 frames are laid out as 3.0's";
  const auto info = dev::natnet_server_info("Motive", 4, 1);
  std::string why;
  const auto v = pr::parse_server_info(info.data(), info.size(), &why);
  ASSERT_TRUE(v.has_value()) << why;
  EXPECT_EQ(v->major, 4);
  EXPECT_EQ(v->minor, 1);
  EXPECT_EQ(info.size(), 4u + 256 + 4 + 4 + 8 + 2 + 1 + 4) << "sServerDescription of NatNet 3+";
}

TEST(NatNetGolden, AFrameWithMarkerSetsAndLabeledMarkersIsSkippedToItsTimestampInEveryVersion) {
  auto f = golden_mocap_frame();
  f.bodies[0].markers = {1.1f, 2.0f, 0.5f, 0.9f, 2.0f, 0.5f, 1.0f, 2.1f, 0.5f};
  for (pr::NatNetVersion v :
       {pr::NatNetVersion{2, 0}, pr::NatNetVersion{2, 6}, pr::NatNetVersion{2, 9}, pr::NatNetVersion{2, 11},
        pr::NatNetVersion{3, 0}, pr::NatNetVersion{3, 1}, pr::NatNetVersion{4, 0}, pr::NatNetVersion{4, 1}}) {
    const auto bytes = dev::natnet_frame(f, v.major, v.minor);
    std::string why;
    const auto back = pr::parse_frame(bytes.data(), bytes.size(), v, &why);
    ASSERT_TRUE(back.has_value()) << int(v.major) << "." << int(v.minor) << ": " << why;
    expect_golden_body(*back, v.major > 2 || v.minor >= 6);
  }
}

// MVN: sample 7, datagram counter 0x80 (the only one), 1 item, time code 1000 ms, character 0,
// 23 body segments, no props or fingers, the right hand (segment ID 11) at Z-up (1, 2, 0.5).
const std::string kMvnHeaderTail = "00 00 00 07  80  01  00 00 03 e8  00  17 00 00  00 00 ";
const std::vector<uint8_t> kMvn02 = hex("4d 58 54 50 30 32 " + kMvnHeaderTail +  // "MXTP02"
                                        "00 20 "                                 // payload 32
                                        "00 00 00 0b  3f 80 00 00  40 00 00 00  3f 00 00 00 "
                                        "3f 80 00 00  00 00 00 00  00 00 00 00  00 00 00 00");  // q = 1 0 0 0
// Type 01 is Y-up and in cm (Xsens's sample parser divides 01 and 03 positions by its
// EULERPOSITIONSCALE = 100; 02 it reads as metres): the same position is (y, z, x) = (200, 50,
// 100) cm; rotation 90 deg about the Y-up frame's y axis, which is the up axis: a yaw of 90 deg.
const std::vector<uint8_t> kMvn01 = hex("4d 58 54 50 30 31 " + kMvnHeaderTail + "00 1c " +
                                        "00 00 00 0b  43 48 00 00  42 48 00 00  42 c8 00 00 "
                                        "00 00 00 00  42 b4 00 00  00 00 00 00");
// Type 03, Y-up, cm: point 1 of segment 11 has ID 256 * 11 + 1 = 2817 (0x0b01).
const std::vector<uint8_t> kMvn03 =
    hex("4d 58 54 50 30 33 " + kMvnHeaderTail + "00 10 " + "00 00 0b 01  43 48 00 00  42 48 00 00  42 c8 00 00");

TEST(MvnGolden, TheParserReadsTypes01And02And03IntoTheZUpFrame) {
  for (const auto* bytes : {&kMvn01, &kMvn02, &kMvn03}) {
    std::string why;
    const auto d = pr::parse_mvn(bytes->data(), bytes->size(), &why);
    ASSERT_TRUE(d.has_value()) << why;
    EXPECT_TRUE(d->pose);
    EXPECT_EQ(d->sample, 7u);
    EXPECT_TRUE(d->last_of_sample);
    EXPECT_EQ(d->time_ms, 1000u);
    ASSERT_EQ(d->items.size(), 1u);
    EXPECT_EQ(d->items[0].id, d->type == 3 ? 2817 : 11);
    const float unit = d->type == 2 ? 1.0f : 100.0f;  // the stream's unit: 02 m, 01 and 03 cm
    EXPECT_FLOAT_EQ(d->items[0].x, 1.0f * unit) << "type " << d->type;
    EXPECT_FLOAT_EQ(d->items[0].y, 2.0f * unit) << "type " << d->type;
    EXPECT_FLOAT_EQ(d->items[0].z, 0.5f * unit) << "type " << d->type;
  }
  std::string why;
  const auto e = pr::parse_mvn(kMvn01.data(), kMvn01.size(), &why);
  ASSERT_TRUE(e && e->items[0].has_orientation);
  const double yaw = 2 * std::atan2(e->items[0].qz, e->items[0].qw);
  EXPECT_NEAR(yaw, M_PI / 2, 1e-6) << "a turn about Y-up's y axis is a yaw in Z-up";
  EXPECT_NEAR(e->items[0].qx, 0, 1e-7);
  EXPECT_NEAR(e->items[0].qy, 0, 1e-7);
}

TEST(MvnGolden, TheEmulatorsStreamerWritesTheSameBytes) {
  dev::MvnSegmentPose hand;
  hand.segment_id = 11;
  hand.x = 1;
  hand.y = 2;
  hand.z = 0.5;
  dev::MvnStreamSettings s;
  s.message_type = 2;
  EXPECT_EQ(dev::mvn_pose_datagrams(s, 7, 1000, {hand}), std::vector<std::vector<uint8_t>>{kMvn02});
  s.message_type = 3;
  EXPECT_EQ(dev::mvn_pose_datagrams(s, 7, 1000, {hand}), std::vector<std::vector<uint8_t>>{kMvn03});
  s.message_type = 1;
  hand.qw = std::cos(M_PI / 4);
  hand.qz = std::sin(M_PI / 4);  // yaw 90 deg
  const auto d = dev::mvn_pose_datagrams(s, 7, 1000, {hand});
  ASSERT_EQ(d.size(), 1u);
  ASSERT_EQ(d[0].size(), kMvn01.size());
  // Euler angles from a quaternion are floats of a computation: the same bytes except the last
  // bit or so of the three angles.
  EXPECT_TRUE(std::equal(kMvn01.begin(), kMvn01.begin() + 40, d[0].begin()));
}

TEST(MvnGolden, ASampleSplitOverTwoDatagramsIsReassembledInEitherOrder) {
  // Two datagrams of sample 9: counters 0x00 and 0x81 (index 1, last), one segment each.
  const auto part0 =
      hex("4d 58 54 50 30 32  00 00 00 09  00  01  00 00 00 00  00  17 00 00  00 00  00 20 "
          "00 00 00 0a  3f 80 00 00  3f 80 00 00  3f 80 00 00  3f 80 00 00 00 00 00 00 00 00 00 00 00 00 00 00");
  const auto part1 =
      hex("4d 58 54 50 30 32  00 00 00 09  81  01  00 00 00 00  00  17 00 00  00 00  00 20 "
          "00 00 00 0b  40 00 00 00  40 00 00 00  40 00 00 00  3f 80 00 00 00 00 00 00 00 00 00 00 00 00 00 00");
  for (bool reversed : {false, true}) {
    pr::MvnSampleAssembler a;
    std::string why;
    const auto first = pr::parse_mvn((reversed ? part1 : part0).data(), 56, &why);
    const auto second = pr::parse_mvn((reversed ? part0 : part1).data(), 56, &why);
    ASSERT_TRUE(first && second) << why;
    EXPECT_FALSE(a.add(*first).has_value()) << "half a sample is not a sample";
    const auto s = a.add(*second);
    ASSERT_TRUE(s.has_value());
    ASSERT_EQ(s->items.size(), 2u);
    EXPECT_EQ(s->items[0].id, 10);
    EXPECT_EQ(s->items[1].id, 11);
    EXPECT_FLOAT_EQ(s->items[1].x, 2.0f);
  }
  dev::MvnStreamSettings big;
  big.max_datagram_bytes = 24 + 32 * 10;
  std::vector<dev::MvnSegmentPose> body(23);
  for (int k = 0; k < 23; ++k) body[k].segment_id = k + 1;
  const auto parts = dev::mvn_pose_datagrams(big, 1, 0, body);
  ASSERT_EQ(parts.size(), 3u);
  EXPECT_EQ(parts[0][10], 0x00);
  EXPECT_EQ(parts[1][10], 0x01);
  EXPECT_EQ(parts[2][10], 0x82) << "spec 2.4.1.3: three datagrams are 0, 1 and 0x82";
}

TEST(MvnGolden, DocumentedNonPoseTypesAreRecognisedAndSkippedUndocumentedOnesAreMalformed) {
  // Type 25 (time code): "00:00:01.000", 12 bytes.
  const auto tc = hex("4d 58 54 50 32 35 " + kMvnHeaderTail + "00 0c " + "30 30 3a 30 30 3a 30 31 2e 30 30 30");
  std::string why;
  const auto d = pr::parse_mvn(tc.data(), tc.size(), &why);
  ASSERT_TRUE(d.has_value()) << why;
  EXPECT_FALSE(d->pose);
  EXPECT_EQ(dev::mvn_time_code_datagram(0, 7, 1000), tc);
  for (int type : {4, 5, 10, 11, 12, 13, 20, 21, 22, 23, 24}) {
    auto other = tc;
    other[4] = static_cast<uint8_t>('0' + type / 10);
    other[5] = static_cast<uint8_t>('0' + type % 10);
    const auto o = pr::parse_mvn(other.data(), other.size(), &why);
    ASSERT_TRUE(o.has_value()) << type << ": " << why;
    EXPECT_FALSE(o->pose) << type;
  }
  auto undocumented = tc;
  undocumented[4] = '9';
  EXPECT_FALSE(pr::parse_mvn(undocumented.data(), undocumented.size(), &why).has_value());
  EXPECT_NE(why.find("undocumented message type 95"), std::string::npos) << why;
  const auto meta = dev::mvn_meta_datagram(1, 3, "operator");
  const auto m = pr::parse_mvn(meta.data(), meta.size(), &why);
  ASSERT_TRUE(m.has_value()) << why;
  EXPECT_EQ(m->type, 12);
  EXPECT_EQ(m->character, 1);
}

// Navdata: drone state 0x80000001 (flying, emergency), sequence 5, vision flag 0; demo option
// (tag 0, 148 bytes): control state 3 (flying) << 16, battery 80 %, pitch 1000 mdeg, roll 0,
// yaw 0, altitude 1000 mm, vx 500 mm/s, vy vz 0, num_frames 0, the detection and drone camera
// rotations (identity) and translations (0), tag index 0, camera type 0; checksum 0x00000a87.
const std::string kIdentity3 =
    "00 00 80 3f 00 00 00 00 00 00 00 00  00 00 00 00 00 00 80 3f 00 00 00 00  00 00 00 00 00 00 00 00 00 00 80 3f ";
const std::vector<uint8_t> kNavdata =
    hex("88 77 66 55  01 00 00 80  05 00 00 00  00 00 00 00 "
        "00 00 94 00 "                            // demo option, 148 bytes
        "00 00 03 00  50 00 00 00 "               // ctrl_state 3 << 16, battery 80
        "00 00 7a 44  00 00 00 00  00 00 00 00 "  // theta 1000.0, phi 0, psi 0
        "e8 03 00 00 "                            // altitude 1000
        "00 00 fa 43  00 00 00 00  00 00 00 00 "  // vx 500.0, vy 0, vz 0
        "00 00 00 00 " +
        kIdentity3 +                            // num_frames, detection camera rotation
        "00 00 00 00 00 00 00 00 00 00 00 00 "  // detection camera translation
        "00 00 00 00  00 00 00 00 " +
        kIdentity3 +                            // tag index, camera type, drone camera rotation
        "00 00 00 00 00 00 00 00 00 00 00 00 "  // drone camera translation
        "ff ff 08 00  87 0a 00 00");            // checksum option

TEST(NavdataGolden, TheParserReadsTheDocumentedDemoOptionAndTheDroneSideWritesIt) {
  std::string why;
  const auto n = pr::parse_navdata(kNavdata.data(), kNavdata.size(), &why);
  ASSERT_TRUE(n.has_value()) << why;
  EXPECT_EQ(n->state, 0x80000001u);
  EXPECT_EQ(n->sequence, 5u);
  ASSERT_TRUE(n->has_demo);
  EXPECT_EQ(n->ctrl_state >> 16, 3u);
  EXPECT_EQ(n->battery_percent, 80u);
  EXPECT_FLOAT_EQ(n->theta_mdeg, 1000.0f);
  EXPECT_EQ(n->altitude_mm, 1000);
  EXPECT_FLOAT_EQ(n->vx_mm_s, 500.0f);
  dev::DroneTelemetry t;
  t.state_bits = 0x80000001u;
  t.sequence = 5;
  t.control_state = 3;
  t.battery_percent = 80;
  t.pitch_mdeg = 1000;
  t.altitude_mm = 1000;
  t.vx_mm_s = 500;
  EXPECT_EQ(dev::navdata_datagram(t), kNavdata);
  auto bad = kNavdata;
  bad[30] ^= 1;  // one bit of theta: the checksum no longer matches
  EXPECT_FALSE(pr::parse_navdata(bad.data(), bad.size(), &why).has_value());
  EXPECT_EQ(why, "checksum mismatch");
  EXPECT_FALSE(pr::parse_navdata(kNavdata.data(), kNavdata.size() - 8, &why).has_value());
  EXPECT_EQ(why, "no checksum option");
  bad = kNavdata;
  bad[0] = 0;
  EXPECT_FALSE(pr::parse_navdata(bad.data(), bad.size(), &why).has_value());
  EXPECT_EQ(why, "bad navdata header");
  bad = kNavdata;
  bad[18] = 0xFF;  // demo option size beyond the datagram
  EXPECT_FALSE(pr::parse_navdata(bad.data(), bad.size(), &why).has_value());
  EXPECT_NE(why.find("overruns"), std::string::npos) << why;
  EXPECT_FALSE(pr::parse_navdata(kNavdata.data(), 10, &why).has_value());
}

TEST(AtGolden, TheDroneSideReadsTheDriversCommandsAsTheGuideWritesThem) {
  // Developer guide 6.5/6.6: AT*REF=<seq>,<bits>; AT*PCMD=<seq>,<flag>,<roll>,<pitch>,<gaz>,<yaw>
  // with floats as the int32 of their bits: -0.8 is -1085485875.
  const std::string wire = pr::at_ref(1, pr::kRefTakeoff) + pr::at_pcmd(2, 0.8, 0, 0, 0) + "AT*BROKEN\r";
  EXPECT_EQ(pr::at_ref(1, pr::kRefTakeoff), "AT*REF=1,290718208\r");
  EXPECT_EQ(pr::at_pcmd(2, 0.8, 0, 0, 0), "AT*PCMD=2,1,0,-1085485875,0,0\r");
  std::size_t bad = 0;
  const auto cmds = dev::read_at_commands(reinterpret_cast<const uint8_t*>(wire.data()), wire.size(), &bad);
  ASSERT_EQ(cmds.size(), 2u);
  EXPECT_EQ(bad, 1u);
  EXPECT_EQ(cmds[0].name, "REF");
  EXPECT_EQ(cmds[0].args, std::vector<std::string>{"290718208"});
  EXPECT_EQ(cmds[1].name, "PCMD");
  EXPECT_FLOAT_EQ(dev::at_float_argument(cmds[1].args[2]), -0.8f) << "pitch = -linear.x";
}

TEST(MyoGolden, TheParserReadsTheStreamersTextAndNotOnArmIsNotUnknown) {
  std::vector<uint8_t> reply(100, 0);
  const std::string text = "fingersSpread ; Right Arm ; Unlocked ; 9 ; 10 ; 11";
  std::copy(text.begin(), text.end(), reply.begin());
  dev::MyoReading r;
  r.pose = "fingersSpread";
  r.roll = 9;
  r.pitch = 10;
  r.yaw = 11;
  EXPECT_EQ(dev::myo_streamer_reply(r), reply);
  std::string why;
  const auto s = pr::parse_myo_reply(reply.data(), reply.size(), &why);
  ASSERT_TRUE(s.has_value()) << why;
  EXPECT_EQ(s->pose, 4);
  EXPECT_TRUE(s->on_arm);
  EXPECT_EQ(s->pitch, 10);
  r.pose = "Not on arm";
  const auto off = dev::myo_streamer_reply(r);
  r.pose = "unknown";
  const auto unknown = dev::myo_streamer_reply(r);
  const auto a = pr::parse_myo_reply(off.data(), off.size(), &why);
  const auto b = pr::parse_myo_reply(unknown.data(), unknown.size(), &why);
  ASSERT_TRUE(a && b);
  EXPECT_FALSE(a->on_arm);
  EXPECT_TRUE(b->on_arm);
  EXPECT_EQ(a->pose, b->pose) << "both carry no gesture; on_arm tells them apart";
}
