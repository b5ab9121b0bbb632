// Interop with a foreign DDS vendor using the ROS 2 definitions: Cyclone DDS (the ROS 2 rmw
// most often used besides Fast DDS) late-joins our latched /uav/safety_distance and decodes it
// exactly; our bilateral_topic decodes a PointStamped that Cyclone publishes. Loopback only.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "bilateral_dds/cdr.hpp"
#include "bilateral_mcap/mcap.hpp"
#include "bilateral_msgs/reflection.hpp"

#include "child_process.hpp"
#include "json_line.hpp"

using bilateral::test::ChildProcess;
using bilateral::test::json_number;
using bilateral::test::last_json_line;
using bilateral::test::temp_path;

namespace {
const std::string kCycloneUri = std::string("CYCLONEDDS_URI=file://") + CYCLONE_CONFIG;
}

TEST(CycloneInterop, CycloneLateJoinerDecodesOurLatchedSafetyDistance) {
  ChildProcess ours({BILATERAL_TOPIC, "pub", "/uav/safety_distance",
                     "{header: {stamp: {sec: 1234}, frame_id: map}, r_s: 0.33818181818181819, r_i: 0.31, r_o: 0.62, "
                     "level: 1, level_count: 12, source: 1, set_by: myo}",
                     "--wait-match", "0", "--keep-alive", "20"},
                    temp_path("fast_pub.log"));
  // Written before Cyclone exists: a Fast DDS reader has received it.
  ChildProcess probe({BILATERAL_TOPIC, "echo", "/uav/safety_distance", "--count", "1", "--timeout", "10"},
                     temp_path("fast_probe.log"));
  ASSERT_EQ(probe.wait(15), 0) << probe.log();
  ChildProcess peer({CYCLONE_PEER, "sub-safety-distance", "10"}, temp_path("cyclone_sub.log"), {kCycloneUri});
  ASSERT_EQ(peer.wait(20), 0) << peer.log();
  const std::string json = last_json_line(peer.log());
  EXPECT_DOUBLE_EQ(json_number(json, "r_s"), 0.33818181818181819);
  EXPECT_DOUBLE_EQ(json_number(json, "r_i"), 0.31);
  EXPECT_DOUBLE_EQ(json_number(json, "r_o"), 0.62);
  EXPECT_EQ(json_number(json, "level"), 1);
  EXPECT_EQ(json_number(json, "level_count"), 12);
  EXPECT_EQ(json_number(json, "source"), 1);
  EXPECT_EQ(json_number(json, "sec"), 1234);
  EXPECT_NE(json.find("\"set_by\":\"myo\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"frame_id\":\"map\""), std::string::npos) << json;
  ours.stop();
}

TEST(CycloneInterop, WeDecodeWhatCyclonePublishes) {
  ChildProcess echo({BILATERAL_TOPIC, "echo", "/interop/point", "--type", "geometry_msgs/msg/PointStamped", "--qos",
                     "event", "--json", "--count", "1", "--timeout", "15"},
                    temp_path("fast_echo.log"));
  // The peer publishes once its writer matched a reader (bounded, 5 s): no wait needed here.
  ChildProcess peer({CYCLONE_PEER, "pub-point", "2.5", "-1.75", "20"}, temp_path("cyclone_pub.log"), {kCycloneUri});
  ASSERT_EQ(echo.wait(20), 0) << echo.log() << peer.log();
  const std::string json = last_json_line(echo.log());
  EXPECT_EQ(json,
            "{\"header\":{\"stamp\":{\"sec\":42,\"nanosec\":0},\"frame_id\":\"map\"},"
            "\"point\":{\"x\":2.5,\"y\":-1.75,\"z\":1.25}}");
  peer.stop();
}

TEST(CycloneInterop, AForeignRsOfFiveCentimetresMidFlightIsRefusedWithAWarning) {
  // The door run, and a foreign participant (Cyclone, as any ROS 2 tool would) publishes
  // r_s = 0.05 m on the latched topic mid-flight: below the UAV's radius, outside [r_i, r_o].
  const std::string out = temp_path("foreign_rs");
  ChildProcess run({"/bin/bash", RUN_SCENARIO, "--environment", "door", "--out", out}, out + ".log");
  ChildProcess flying({BILATERAL_TOPIC, "echo", "/uav/setpoint", "--count", "150", "--timeout", "40"},
                      temp_path("foreign_rs_sp.log"));
  ASSERT_EQ(flying.wait(50), 0) << "3 s of setpoints: the UAV is on its way";
  ChildProcess peer({CYCLONE_PEER, "pub-safety-distance", "0.05", "3"}, temp_path("cyclone_rs.log"), {kCycloneUri});
  ASSERT_EQ(peer.wait(30), 0) << peer.log();
  EXPECT_GE(json_number(last_json_line(peer.log()), "matched"), 1) << peer.log();
  ASSERT_EQ(run.wait(120), 0) << run.log();
  const std::string json = last_json_line(run.log());
  EXPECT_EQ(json_number(json, "reached"), 1) << json;
  EXPECT_EQ(json_number(json, "collisions"), 0) << json;
  EXPECT_GT(json_number(json, "min_gap_m"), 0.05) << "the executor never flew a 5 cm band";
  // The refusal is on /uav/warning (in the recording), naming the foreign publisher.
  const auto rec = bilateral::mcap::read_file(out + "/recording.mcap");
  uint16_t warn = 0, setpoint = 0;
  for (const auto& c : rec.channels) {
    if (c.topic == "/uav/warning") warn = c.id;
    if (c.topic == "/uav/setpoint") setpoint = c.id;
  }
  int refused = 0;
  double min_rs = 1e9;
  for (const auto& m : rec.messages) {
    if (m.channel_id == warn) {
      bilateral_msgs::msg::Warning w;
      if (bilateral::dds::from_cdr(m.data, w) &&
          w.code() == bilateral_msgs::msg::Warning_Constants::UNSAFE_VALUE_REFUSED) {
        ++refused;
        EXPECT_NE(w.text().find("cyclone_peer"), std::string::npos) << w.text();
        EXPECT_EQ(w.source(), "setpoint_selector");
      }
    } else if (m.channel_id == setpoint) {
      bilateral_msgs::msg::Setpoint s;
      if (bilateral::dds::from_cdr(m.data, s)) min_rs = std::min(min_rs, s.r_s());
    }
  }
  EXPECT_EQ(refused, 1);
  EXPECT_GE(min_rs, 0.31 - 1e-9) << "no setpoint ever carried the refused r_s";
}

// Cyclone DDS reads our ros_discovery_info with its own types written from rmw_dds_common
// (tests/interop/ros2_dds_types.idl: Gid = 16 bytes, node names, GUID sequences), as a ROS 2
// Jazzy graph cache on rmw_cyclonedds would: the node's name, namespace and its one reader.
// Mutation checked: an announcer that leaves out the reader GUIDs fails the reader count.
TEST(CycloneInterop, CycloneDecodesOurRosDiscoveryInfoInTheJazzyLayout) {
  ChildProcess ours({BILATERAL_TOPIC, "echo", "/uav/state", "--timeout", "15", "--name", "graph_probe"},
                    temp_path("fast_graph.log"));
  ChildProcess peer({CYCLONE_PEER, "sub-graph", "4"}, temp_path("cyclone_graph.log"), {kCycloneUri});
  ASSERT_EQ(peer.wait(20), 0) << peer.log();
  const std::string log = peer.log();
  // The latest announcement counts (a graph cache keeps the last): the first one may predate the
  // probe's reader, if Cyclone joined before it was created.
  const auto at = log.rfind("\"name\":\"graph_probe\"");
  ASSERT_NE(at, std::string::npos) << log;
  const std::string node = log.substr(log.rfind('{', at), log.find('}', at) - log.rfind('{', at) + 1);
  EXPECT_NE(node.find("\"namespace\":\"/\""), std::string::npos) << node;
  EXPECT_EQ(json_number(node, "readers"), 1) << "its /uav/state reader: " << node;
  EXPECT_EQ(json_number(node, "writers"), 0) << node;
  ours.stop();
}

// A fleet as a ROS 2 Jazzy graph on rmw_cyclonedds sees it: two UAVs flying on loopback
// (fleet_experiment.sh --uavs 2 --local, the one supervisor), and Cyclone DDS decoding
// ros_discovery_info with its own types: every component of each UAV a node in that UAV's
// namespace (what `ros2 node list` shows as /uav1/path_generator, /uav2/path_generator, ...),
// none outside them; and the one supervisor one node, /operator_sim, whose readers and writers
// are both UAVs' (a single UAV's operator_sim has 5 topic readers and 4 topic writers).
TEST(CycloneInterop, CycloneSeesEachUavsNodesInItsNamespace) {
  const std::string out = temp_path("fleet_graph");
  ChildProcess fleet({"/bin/bash", FLEET_EXPERIMENT, "--uavs", "2", "--local", "--out", out}, out + ".log");
  // Once both UAVs fly (each run's recording has its first state), the graph is complete.
  ChildProcess flying({BILATERAL_TOPIC, "echo", "/uav/setpoint", "--ns", "/uav2", "--count", "20", "--timeout", "60"},
                      temp_path("fleet_graph_sp.log"));
  ASSERT_EQ(flying.wait(70), 0) << flying.log();
  ChildProcess peer({CYCLONE_PEER, "sub-graph", "4"}, temp_path("cyclone_fleet_graph.log"), {kCycloneUri});
  ASSERT_EQ(peer.wait(20), 0) << peer.log();
  const std::string log = peer.log();
  for (const char* ns : {"/uav1", "/uav2"}) {
    for (const char* node : {"path_generator", "setpoint_selector", "position_controller", "uav_sim",
                             "parameter_handler", "task_manager", "feedback_generator", "mission_monitor"}) {
      const std::string entry = std::string("{\"namespace\":\"") + ns + "\",\"name\":\"" + node + "\"";
      EXPECT_NE(log.find(entry), std::string::npos) << ns << "/" << node << " not in the graph:\n" << log;
    }
  }
  EXPECT_EQ(log.find("{\"namespace\":\"/\",\"name\":\"path_generator\""), std::string::npos)
      << "a UAV's node outside its namespace:\n"
      << log;
  const auto at = log.rfind("{\"namespace\":\"/\",\"name\":\"operator_sim\"");
  ASSERT_NE(at, std::string::npos) << "the one supervisor is not in the graph:\n" << log;
  const std::string op = log.substr(at, log.find('}', at) - at + 1);
  EXPECT_GE(json_number(op, "readers"), 10) << op;
  EXPECT_GE(json_number(op, "writers"), 8) << op;
  ASSERT_EQ(fleet.wait(120), 0) << fleet.log();
  EXPECT_EQ(json_number(last_json_line(fleet.log()), "reached"), 2) << fleet.log();
}

namespace {
// Cyclone DDS's own DDS Security plugins (libdds_security_*, a second implementation of the
// standard), found where Debian installs them; "" when they are not there.
std::string cyclone_security_dir() {
  for (const char* root : {"/usr/lib", "/usr/local/lib"}) {
    std::error_code ec;
    for (auto it = std::filesystem::recursive_directory_iterator(root, ec);
         !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
      if (it->path().filename() == "libdds_security_auth.so") return it->path().parent_path().string();
    }
  }
  return "";
}
// A Cyclone configuration: our loopback settings plus DDS Security with an enclave of our keystore.
std::string cyclone_secure_uri(const std::string& libs, const std::string& enclave_dir, const std::string& tag) {
  std::ifstream in(CYCLONE_CONFIG);
  std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string f = "file:" + enclave_dir + "/";
  const std::string security =
      "    <Security>\n"
      "      <Authentication>\n"
      "        <Library path=\"" +
      libs +
      "/libdds_security_auth.so\" initFunction=\"init_authentication\" "
      "finalizeFunction=\"finalize_authentication\"/>\n"
      "        <IdentityCA>" +
      f +
      "identity_ca.cert.pem</IdentityCA>\n"
      "        <IdentityCertificate>" +
      f +
      "cert.pem</IdentityCertificate>\n"
      "        <PrivateKey>" +
      f +
      "key.pem</PrivateKey>\n"
      "      </Authentication>\n"
      "      <AccessControl>\n"
      "        <Library path=\"" +
      libs +
      "/libdds_security_ac.so\" initFunction=\"init_access_control\" "
      "finalizeFunction=\"finalize_access_control\"/>\n"
      "        <PermissionsCA>" +
      f +
      "permissions_ca.cert.pem</PermissionsCA>\n"
      "        <Governance>" +
      f +
      "governance.p7s</Governance>\n"
      "        <Permissions>" +
      f +
      "permissions.p7s</Permissions>\n"
      "      </AccessControl>\n"
      "      <Cryptographic>\n"
      "        <Library path=\"" +
      libs +
      "/libdds_security_crypto.so\" initFunction=\"init_crypto\" "
      "finalizeFunction=\"finalize_crypto\"/>\n"
      "      </Cryptographic>\n"
      "    </Security>\n";
  xml.insert(xml.rfind("  </Domain>"), security);
  const std::string path = temp_path(tag + ".xml");
  std::ofstream(path) << xml;
  return "CYCLONEDDS_URI=file://" + path;
}
}  // namespace

// Our keystore against a second implementation of DDS Security: a Cyclone DDS participant with
// an enclave made by launch_scripts/keystore.sh (Cyclone's own plugins parse the certificates,
// the governance and the permissions) authenticates with our secured parameter_handler and gets
// its r_s; with an identity that may not publish r_s its writer is refused; unsecured it gets
// nothing. (Cyclone accepts domain ids 0..230 in the governance: the keystore grants those.)
TEST(CycloneInterop, ACycloneParticipantWithAnEnclaveOfOurKeystoreJoinsOurSecuredDomain) {
  const std::string libs = cyclone_security_dir();
  if (libs.empty()) GTEST_SKIP() << "Cyclone DDS's security plugins (libdds_security_auth.so) are not installed";
  const std::string ks = temp_path("cyclone_keystore");
  std::filesystem::remove_all(ks);
  const std::string script = std::filesystem::path(RUN_SCENARIO).parent_path().string() + "/keystore.sh";
  const std::vector<std::string> env = {std::string("BILATERAL_BIN=") + INSTALL_BIN};
  auto keystore = [&](std::vector<std::string> args, const std::string& tag) {
    args.insert(args.begin(), {"/bin/bash", script});
    ChildProcess p(args, temp_path(tag), env);
    return p.wait(60);
  };
  ASSERT_EQ(keystore({"init", ks}, "cyc_ks_init.log"), 0);
  ASSERT_EQ(keystore({"add", ks, "observer", "--subscribe", "/uav/safety_distance"}, "cyc_ks_obs.log"), 0);
  ASSERT_EQ(keystore({"add", ks, "intruder", "--publish", "/uav/target"}, "cyc_ks_intr.log"), 0);
  ChildProcess handler({std::string(INSTALL_BIN) + "/parameter_handler", "--secure", ks},
                       temp_path("cyc_sec_handler.log"));

  ChildProcess observer({CYCLONE_PEER, "sub-safety-distance", "15"}, temp_path("cyc_sec_obs.log"),
                        {cyclone_secure_uri(libs, ks + "/enclaves/observer", "cyclone_observer")});
  ASSERT_EQ(observer.wait(30), 0) << "the secured Cyclone peer gets our r_s\n" << observer.log() << handler.log();
  const std::string rs = last_json_line(observer.log());
  EXPECT_DOUBLE_EQ(json_number(rs, "r_s"), 0.62) << rs;
  EXPECT_EQ(json_number(rs, "level"), 11) << rs;

  ChildProcess intruder({CYCLONE_PEER, "pub-safety-distance", "0.31", "1"}, temp_path("cyc_sec_intr.log"),
                        {cyclone_secure_uri(libs, ks + "/enclaves/intruder", "cyclone_intruder")});
  EXPECT_EQ(intruder.wait(30), 2) << "Cyclone refuses the writer the permissions do not allow\n" << intruder.log();

  ChildProcess unsecured({CYCLONE_PEER, "sub-safety-distance", "4"}, temp_path("cyc_unsec.log"), {kCycloneUri});
  EXPECT_EQ(unsecured.wait(20), 1) << "an unsecured Cyclone participant gets nothing\n" << unsecured.log();
  EXPECT_EQ(handler.stop(), 0) << handler.log();
}
