// DDS Security, tried as an intruder would: a keystore made by launch_scripts/keystore.sh (one
// identity per node, each allowed exactly its declared topics); the secured door experiment
// flies; an identity of the keystore without publish permission on /uav/safety_distance gets no
// writer and the UAV's r_s never changes; an unsecured participant, one with a certificate of
// another CA and one with tampered permissions receive nothing and inject nothing; and with
// encryption on, the payloads on the wire do not carry the plain sample (a raw capture of the
// loopback interface, checked against the same capture without encryption).
#include <gtest/gtest.h>
#include <linux/if_packet.h>
#include <net/ethernet.h>
#include <net/if.h>
#include <sys/socket.h>
#include <unistd.h>

#include <arpa/inet.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "child_process.hpp"
#include "json_line.hpp"
#include "wait_until.hpp"

using bilateral::test::ChildProcess;
using bilateral::test::json_number;
using bilateral::test::last_json_line;
using bilateral::test::temp_path;
using bilateral::test::wait_until;

namespace {
const std::string kBin = INSTALL_BIN;
const std::string kKeystoreScript = LAUNCH_SCRIPTS "/keystore.sh";
const std::vector<std::string> kEnv = {"BILATERAL_BIN=" INSTALL_BIN};

int run(const std::vector<std::string>& argv, const std::string& tag, std::string* log = nullptr, double timeout = 60) {
  ChildProcess p(argv, temp_path(tag), kEnv);
  const int rc = p.wait(timeout);
  if (log) *log = p.log();
  return rc;
}
int keystore(const std::vector<std::string>& args, const std::string& tag, std::string* log = nullptr) {
  std::vector<std::string> argv = {"/bin/bash", kKeystoreScript};
  argv.insert(argv.end(), args.begin(), args.end());
  return run(argv, tag, log);
}
// A keystore with the system's identities and the test's own: an observer of r_s, an intruder
// allowed to publish targets only, and a prober that writes and reads warnings.
std::string make_keystore(const std::string& name) {
  const std::string ks = temp_path(name);
  std::filesystem::remove_all(ks);
  EXPECT_EQ(keystore({"init", ks}, name + "_init.log"), 0);
  EXPECT_EQ(keystore({"add", ks, "observer", "--subscribe", "/uav/safety_distance"}, name + "_obs.log"), 0);
  EXPECT_EQ(keystore({"add", ks, "intruder", "--publish", "/uav/target"}, name + "_intr.log"), 0);
  EXPECT_EQ(
      keystore({"add", ks, "prober", "--publish", "/uav/warning", "--subscribe", "/uav/warning"}, name + "_prob.log"),
      0);
  return ks;
}
const std::string& shared_keystore() {
  static const std::string ks = make_keystore("keystore");
  return ks;
}
// r_s samples one identity receives within timeout_s (bilateral_topic echo, at most `count`).
int rs_samples(const std::vector<std::string>& security, int count, double timeout_s, const std::string& tag,
               std::string* out = nullptr) {
  std::vector<std::string> argv = {kBin + "/bilateral_topic"};
  argv.insert(argv.end(), security.begin(), security.end());
  for (const std::string& a :
       {std::string("echo"), std::string("/uav/safety_distance"), std::string("--json"), std::string("--count"),
        std::to_string(count), std::string("--timeout"), std::to_string(timeout_s)})
    argv.push_back(a);
  std::string log;
  run(argv, tag, &log, timeout_s + 20);
  if (out) *out = log;
  int n = 0;
  for (std::size_t at = log.find("\"r_s\""); at != std::string::npos; at = log.find("\"r_s\"", at + 1)) ++n;
  return n;
}
}  // namespace

TEST(Security, TheKeystoreVerifiesAndATamperedFileIsNamedByTheToolAndByTheComponent) {
  const std::string& ks = shared_keystore();
  std::string out;
  EXPECT_EQ(keystore({"verify", ks}, "verify_ok.log", &out), 0) << out;
  EXPECT_NE(out.find("ok   setpoint_selector (CN=/setpoint_selector)"), std::string::npos) << out;
  // Tampered: one permitted topic changed in the signed permissions of setpoint_selector.
  const std::string bad = temp_path("keystore_tampered");
  std::filesystem::remove_all(bad);
  std::filesystem::copy(ks, bad, std::filesystem::copy_options::recursive);
  const std::string p7s = bad + "/enclaves/setpoint_selector/permissions.p7s";
  {
    std::ifstream in(p7s);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto at = text.find("rt/uav/setpoint");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 15, "rt/uav/cmd_vel_");
    std::ofstream(p7s) << text;
  }
  EXPECT_EQ(keystore({"verify", bad}, "verify_bad.log", &out), 1) << out;
  EXPECT_NE(out.find("FAIL setpoint_selector: " + p7s + ": signature does not verify"), std::string::npos) << out;
  // The component checks its own files before it joins: exit 2, naming the file.
  EXPECT_EQ(run({kBin + "/setpoint_selector", "--secure", bad, "--check"}, "tampered_check.log", &out), 2) << out;
  EXPECT_NE(out.find(p7s), std::string::npos) << out;
  // A missing enclave is named too.
  EXPECT_EQ(
      run({kBin + "/setpoint_selector", "--secure", ks, "--identity", "/nobody", "--check"}, "noenclave.log", &out), 2);
  EXPECT_NE(out.find("enclaves/nobody: no such enclave"), std::string::npos) << out;
}

TEST(Security, TheSecuredDoorExperimentFlies) {
  std::string log;
  const int rc = run({"/bin/bash", LAUNCH_SCRIPTS "/door_experiment.sh", "--secure", shared_keystore(), "--no-record",
                      "--out", temp_path("secured_door")},
                     "secured_door.log", &log, 180);
  const std::string json = last_json_line(log);
  EXPECT_EQ(rc, 0) << json << "\n" << log;
  EXPECT_EQ(json_number(json, "reached"), 1) << json;
  EXPECT_EQ(json_number(json, "collisions"), 0) << json;
  EXPECT_EQ(json_number(json, "operator_interventions"), 2) << "the operator's gestures reach the UAV: " << json;
}

TEST(Security, OnlyTheParameterHandlerSetsRsAndOutsidersReceiveAndInjectNothing) {
  const std::string& ks = shared_keystore();
  ChildProcess handler({kBin + "/parameter_handler", "--secure", ks}, temp_path("sec_handler.log"), kEnv);
  const std::vector<std::string> observer = {"--secure", ks, "--identity", "/observer"};
  std::string out;
  ASSERT_TRUE(wait_until([&] { return rs_samples(observer, 1, 5, "sec_obs_first.log", &out) == 1; }, 30))
      << "the permitted observer gets the latched r_s\n"
      << out << handler.log();
  EXPECT_NE(out.find("\"level\":11"), std::string::npos) << "r_o, level 11: " << out;

  // An identity of the keystore without publish permission on /uav/safety_distance: no writer.
  const std::string forged = "{r_s: 0.31, r_i: 0.31, r_o: 0.62, level: 0, level_count: 12, set_by: intruder}";
  EXPECT_EQ(
      run({kBin + "/bilateral_topic", "--secure", ks, "--identity", "/intruder", "pub", "/uav/safety_distance", forged},
          "sec_intruder.log", &out),
      2)
      << out;
  EXPECT_NE(out.find("cannot create writer on 'rt/uav/safety_distance'"), std::string::npos) << out;
  // Unsecured, and with a certificate of another CA (a keystore of its own): their r_s.
  const std::string other = make_keystore("keystore_other");
  EXPECT_NE(run({kBin + "/bilateral_topic", "pub", "/uav/safety_distance", forged, "--count", "20", "--rate", "10"},
                "sec_unsecured_pub.log"),
            -1);
  run({kBin + "/bilateral_topic", "--secure", other, "--identity", "/parameter_handler", "pub", "/uav/safety_distance",
       forged, "--count", "20", "--rate", "10"},
      "sec_foreign_pub.log");
  // The observer still sees one r_s only: the handler's (a second sample never comes).
  EXPECT_EQ(rs_samples(observer, 2, 4, "sec_obs_after.log", &out), 1) << out;
  EXPECT_EQ(out.find("\"level\":0"), std::string::npos) << "the forged r_s never arrived: " << out;

  // Receiving: nothing for an unsecured participant, for another CA's, and for tampered files
  // (the tool refuses to start on its own check; Fast DDS would refuse the signature too).
  EXPECT_EQ(rs_samples({}, 1, 4, "sec_unsecured_echo.log", &out), 0) << out;
  EXPECT_EQ(rs_samples({"--secure", other, "--identity", "/observer"}, 1, 4, "sec_foreign_echo.log", &out), 0) << out;
  const std::string bad = temp_path("keystore_tampered_observer");
  std::filesystem::remove_all(bad);
  std::filesystem::copy(ks, bad, std::filesystem::copy_options::recursive);
  {
    const std::string p7s = bad + "/enclaves/observer/permissions.p7s";
    std::ifstream in(p7s);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text.replace(text.find("rt/uav/safety_distance"), 22, "rt/uav/*              ");
    std::ofstream(p7s) << text;
  }
  EXPECT_EQ(rs_samples({"--secure", bad, "--identity", "/observer"}, 1, 4, "sec_tampered_echo.log", &out), 0) << out;
  EXPECT_EQ(handler.stop(), 0) << handler.log();
}

namespace {
// Every UDP payload on the loopback interface for `seconds` (root: a raw packet socket), as one
// string to search.
std::string capture_loopback(double seconds) {
  const int fd = socket(AF_PACKET, SOCK_RAW, htons(ETH_P_ALL));
  if (fd < 0) return "";
  sockaddr_ll addr{};
  addr.sll_family = AF_PACKET;
  addr.sll_protocol = htons(ETH_P_ALL);
  addr.sll_ifindex = static_cast<int>(if_nametoindex("lo"));
  bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr);
  timeval tv{0, 100000};
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  std::string all;
  std::vector<char> buf(70000);
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    const ssize_t n = recv(fd, buf.data(), buf.size(), 0);
    if (n > 0) all.append(buf.data(), static_cast<std::size_t>(n));
  }
  close(fd);
  return all;
}
// The prober's warnings (a marker in their text) seen by a second prober, with the capture.
struct Probe {
  int received = 0;
  bool marker_on_wire = false;
};
Probe probe(const std::string& ks, bool encrypt, const std::string& marker) {
  std::vector<std::string> sec = {"--secure", ks, "--identity", "/prober"};
  if (encrypt) sec.push_back("--secure-encrypt");
  std::vector<std::string> echo = {kBin + "/bilateral_topic"};
  echo.insert(echo.end(), sec.begin(), sec.end());
  for (const char* a : {"echo", "/uav/warning", "--json", "--count", "5", "--timeout", "15"}) echo.push_back(a);
  ChildProcess reader(echo, temp_path(encrypt ? "probe_echo_enc.log" : "probe_echo_plain.log"), kEnv);
  std::vector<std::string> pub = {kBin + "/bilateral_topic"};
  pub.insert(pub.end(), sec.begin(), sec.end());
  for (const std::string& a : {std::string("pub"), std::string("/uav/warning"),
                               "{code: 1, severity: 1, active: true, source: prober, text: " + marker + "}",
                               std::string("--count"), std::string("40"), std::string("--rate"), std::string("10")})
    pub.push_back(a);
  std::string wire;
  std::thread capture([&] { wire = capture_loopback(6.0); });
  ChildProcess writer(pub, temp_path(encrypt ? "probe_pub_enc.log" : "probe_pub_plain.log"), kEnv);
  capture.join();
  writer.wait(20);
  reader.wait(20);
  Probe p;
  for (std::size_t at = reader.log().find(marker); at != std::string::npos; at = reader.log().find(marker, at + 1))
    ++p.received;
  p.marker_on_wire = wire.find(marker) != std::string::npos;
  return p;
}
}  // namespace

TEST(Security, WithEncryptionThePayloadsOnTheWireDoNotCarryThePlainSample) {
  if (geteuid() != 0) GTEST_SKIP() << "a raw capture of the loopback interface needs root";
  const std::string& ks = shared_keystore();
  const std::string marker = "PLAIN-MARKER-" + std::to_string(getpid());
  const Probe plain = probe(ks, false, marker);
  ASSERT_GT(plain.received, 0) << "the secured probe works";
  ASSERT_TRUE(plain.marker_on_wire) << "the capture sees payloads (authentication and access control alone "
                                       "leave them readable)";
  const Probe encrypted = probe(ks, true, marker);
  EXPECT_GT(encrypted.received, 0) << "the encrypted probe works";
  EXPECT_FALSE(encrypted.marker_on_wire) << "an encrypted payload must not carry the plain text";
}
