// A participant refuses to start, with a message naming the problem, on a missing or malformed
// profiles file, an unknown profile or an invalid domain id; nothing falls back to defaults.
#include <gtest/gtest.h>

#include <fstream>

#include "bilateral_dds/node.hpp"
#include "child_process.hpp"

namespace bd = bilateral::dds;
using bilateral::test::ChildProcess;
using bilateral::test::temp_path;

namespace {
struct Outcome {
  int rc;
  std::string log;
};
Outcome run_echo(std::vector<std::string> extra, std::vector<std::string> env = {}) {
  std::vector<std::string> argv = {BILATERAL_TOPIC, "echo", "/uav/state", "--timeout", "1"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  ChildProcess p(argv, temp_path("bad_setup.log"), env);
  const int rc = p.wait(15);
  return {rc, p.log()};
}
}  // namespace

TEST(DdsBadSetup, MissingProfilesFileExitsNonZeroNamingTheFile) {
  const auto o = run_echo({"--profiles-file", "/nonexistent/profiles.xml"});
  EXPECT_EQ(o.rc, 2);
  EXPECT_NE(o.log.find("cannot load DDS profiles file '/nonexistent/profiles.xml'"), std::string::npos) << o.log;
  EXPECT_NE(o.log.find("refusing to start"), std::string::npos) << o.log;
}

TEST(DdsBadSetup, MalformedProfilesFileExitsNonZero) {
  const std::string path = temp_path("broken.xml");
  std::ofstream(path) << "<dds><profiles><participant profile_name=\"localhost\"><rtps>";
  const auto o = run_echo({"--profiles-file", path});
  EXPECT_EQ(o.rc, 2);
  EXPECT_NE(o.log.find("cannot load DDS profiles file '" + path + "'"), std::string::npos) << o.log;
}

TEST(DdsBadSetup, ProfilesFileFromEnvironmentIsHonouredAndChecked) {
  const auto o = run_echo({}, {"BILATERAL_DDS_PROFILES=/nonexistent/env_profiles.xml"});
  EXPECT_EQ(o.rc, 2);
  EXPECT_NE(o.log.find("/nonexistent/env_profiles.xml"), std::string::npos) << o.log;
}

TEST(DdsBadSetup, UnknownProfileNameExitsNonZeroNamingIt) {
  const auto o = run_echo({"--profile", "no_such_profile"});
  EXPECT_EQ(o.rc, 2);
  EXPECT_NE(o.log.find("DDS profile 'no_such_profile' is not defined"), std::string::npos) << o.log;
}

TEST(DdsBadSetup, InvalidDomainIdsAreRejected) {
  for (const std::string bad : {"233", "-1", "abc", "7x"}) {
    const auto o = run_echo({}, {"ROS_DOMAIN_ID=" + bad});
    EXPECT_EQ(o.rc, 2) << bad;
    EXPECT_NE(o.log.find("invalid domain id '" + bad + "' from ROS_DOMAIN_ID"), std::string::npos) << o.log;
  }
  const auto o = run_echo({"--domain", "500"});
  EXPECT_EQ(o.rc, 2);
  EXPECT_NE(o.log.find("invalid domain id '500' from --domain"), std::string::npos) << o.log;
}

TEST(DdsBadSetup, InProcessNodeThrowsOnUnknownProfile) {
  bd::NodeOptions o;
  o.name = "x";
  o.profile = "missing";
  EXPECT_THROW(bd::Node n(o), bd::DdsSetupError);
}

TEST(DdsBadSetup, PublishToolRejectsSamplesThatDoNotFitTheType) {
  struct Case {
    std::string sample, expect;
  };
  for (const Case& c :
       {Case{"{point: {x: fast}}", "point.x: expected a number, got 'fast'"},
        Case{"{pointt: {x: 1}}", "unknown field 'pointt'"},
        Case{"{point: [1, 2]}", "point: expected a mapping of fields"},
        Case{"{header: {stamp: {sec: 99999999999}}}", "header.stamp.sec: value 99999999999 is out of range"},
        Case{"{point: {x: nan}}", "field 'point.x' is not a finite number"},
        Case{"{point: {x: 1", "not valid YAML/JSON"}}) {
    ChildProcess p({BILATERAL_TOPIC, "pub", "/uav/target", c.sample, "--wait-match", "0"}, temp_path("pub_bad.log"));
    EXPECT_EQ(p.wait(15), 2) << c.sample;
    EXPECT_NE(p.log().find(c.expect), std::string::npos) << c.sample << "\n" << p.log();
  }
}
