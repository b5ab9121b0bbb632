// The operator GUI: known elements appear where the state says they are (pixel checks on the
// rendered frame), a synthetic click in the headless GUI publishes the clicked target, and the
// real window runs (Qt offscreen platform) and writes its last frame. A fleet's GUI shows every
// UAV and sends the click to the selected one's namespace only.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <memory>
#include <tuple>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "bilateral_gui/render.hpp"
#include "child_process.hpp"
#include "json_line.hpp"

namespace gui = bilateral::gui;
namespace core = bilateral::core;
using bilateral::test::ChildProcess;
using bilateral::test::json_number;
using bilateral::test::last_json_line;
using bilateral::test::temp_path;

namespace {
core::ObstacleMap door() {
  return core::ObstacleMap::from_segments({{{0, 3}, {2.15, 3}}, {{2.85, 3}, {5, 3}}}, core::Bounds{{0, 0}, {5, 6}},
                                          0.05, true);
}
bool near_colour(const cv::Mat& img, cv::Point p, const cv::Scalar& c, int radius = 2) {
  for (int dy = -radius; dy <= radius; ++dy)
    for (int dx = -radius; dx <= radius; ++dx) {
      const cv::Vec3b v = img.at<cv::Vec3b>(p.y + dy, p.x + dx);
      if (std::abs(v[0] - c[0]) < 40 && std::abs(v[1] - c[1]) < 40 && std::abs(v[2] - c[2]) < 40) return true;
    }
  return false;
}
}  // namespace

TEST(GuiRender, ElementsAppearWhereTheStateSaysTheyAre) {
  const auto map = door();
  const core::WeightGrid wg(map, core::TravelWeightParams{}, core::RsMode::AwareOfLimits);
  const gui::View view(map.bounds(), 800);
  const cv::Mat bg = gui::render_background(map, wg, view);
  gui::GuiState s;
  s.x_c = core::Vec2(1.0, 1.0);
  s.velocity = core::Vec2(0.0, 0.8);
  s.x_p = core::Vec2(2.0, 2.0);
  s.x_sp = core::Vec2(1.4, 1.4);
  s.target = core::Vec2(4.0, 5.0);
  s.path = {{1.0, 1.0}, {2.5, 2.5}, {2.5, 3.5}, {4.2, 5.2}};
  s.r_s = 0.5;
  s.level = 6;
  s.levels = 12;
  const cv::Mat f = gui::render_frame(bg, view, s);
  EXPECT_TRUE(near_colour(f, view.px(*s.x_p), gui::kXpRed)) << "x_p: red cross";
  EXPECT_TRUE(near_colour(f, view.px(*s.x_sp), gui::kXspOrange)) << "x_sp: orange cross";
  EXPECT_TRUE(near_colour(f, view.px(*s.target), gui::kTargetMagenta)) << "target: magenta cross";
  EXPECT_TRUE(near_colour(f, view.px(s.path.back()), gui::kPathGreen)) << "x_t: green cross";
  EXPECT_TRUE(near_colour(f, view.px(core::Vec2(2.5, 3.0)), gui::kPathGreen)) << "path: green through the door";
  EXPECT_TRUE(near_colour(f, view.px(core::Vec2(1.5, 1.0)), gui::kRsRed)) << "r_s circle: 0.5 m right of x_c";
  EXPECT_TRUE(near_colour(f, view.px(core::Vec2(1.0, 0.5)), gui::kRsRed)) << "r_s circle: 0.5 m below x_c";
  EXPECT_TRUE(near_colour(f, view.px(core::Vec2(1.0, 1.4)), gui::kVelocityYellow)) << "velocity: yellow, up";
  EXPECT_TRUE(near_colour(f, view.px(core::Vec2(1.0, 3.0)), gui::kObstacleBlack)) << "wall";
  // Travel weight: blue next to the wall, white in the open.
  const cv::Vec3b near_wall = bg.at<cv::Vec3b>(view.px(core::Vec2(1.0, 3.4)));
  const cv::Vec3b open = bg.at<cv::Vec3b>(view.px(core::Vec2(1.0, 1.5)));
  EXPECT_EQ(near_wall[0], 255);
  EXPECT_LT(near_wall[2], 200) << "shaded blue";
  EXPECT_EQ(open, cv::Vec3b(255, 255, 255));
  // Pixel <-> world round trip.
  const core::Vec2 q = view.world(view.px(core::Vec2(3.3, 4.4)).x, view.px(core::Vec2(3.3, 4.4)).y);
  EXPECT_NEAR(q.x(), 3.3, 1.0 / view.scale());
  EXPECT_NEAR(q.y(), 4.4, 1.0 / view.scale());
}

TEST(GuiRender, AFleetFrameShowsEveryUavLabelledAndAStatusLineEach) {
  const auto map = door();
  const core::WeightGrid wg(map, core::TravelWeightParams{}, core::RsMode::AwareOfLimits);
  const gui::View view(map.bounds(), 800, gui::fleet_status_px(2));
  const cv::Mat bg = gui::render_background(map, wg, view);
  std::vector<gui::FleetMember> fleet(2);
  fleet[0].name = "uav1";
  fleet[0].state.x_c = core::Vec2(1.0, 1.0);
  fleet[0].state.r_s = 0.5;
  fleet[1].name = "uav2";
  fleet[1].state.x_c = core::Vec2(4.0, 1.5);
  fleet[1].state.r_s = 0.4;
  fleet[1].state.blocked = true;  // it asks for help: its label is red
  const cv::Mat f = gui::render_fleet_frame(bg, view, fleet, 0);
  EXPECT_TRUE(near_colour(f, view.px(core::Vec2(1.5, 1.0)), gui::kRsRed)) << "uav1's r_s circle";
  EXPECT_TRUE(near_colour(f, view.px(core::Vec2(4.4, 1.5)), gui::kRsRed)) << "uav2's r_s circle";
  auto red_label_near = [&](const core::Vec2& x_c) {  // the k-th label: 8 px right of x_c, 8 + 16 k px up
    const cv::Point c = view.px(x_c);
    for (int y = c.y - 40; y <= c.y - 6; ++y)
      for (int x = c.x + 8; x <= c.x + 60; ++x) {
        const cv::Vec3b v = f.at<cv::Vec3b>(y, x);
        if (v[2] > 200 && v[1] < 60 && v[0] < 60) return true;
      }
    return false;
  };
  EXPECT_TRUE(red_label_near(*fleet[1].state.x_c)) << "uav2 HELP, in red";
  EXPECT_FALSE(red_label_near(*fleet[0].state.x_c)) << "uav1 asks for nothing";
  EXPECT_EQ(f.rows, view.size().height);
  EXPECT_EQ(gui::fleet_status_px(2), 2 * gui::fleet_status_px(1) - 2) << "a status line per UAV";
}

TEST(GuiProcess, SyntheticClickPublishesTheClickedTarget) {
  const gui::View view(door().bounds(), 800);
  const cv::Point c = view.px(core::Vec2(4.0, 5.0));
  const std::string snap = temp_path("gui.png");
  ChildProcess echo({BILATERAL_TOPIC, "echo", "/operator/select_target", "--json", "--count", "1", "--timeout", "15"},
                    temp_path("click_echo.log"));
  ChildProcess g({GUI, "--headless", "--scenario", SCENARIO, "--config", PLANNER_CONFIG, "--duration", "4", "--click",
                  std::to_string(c.x) + "," + std::to_string(c.y), "--click-at", "2", "--snapshot", snap},
                 temp_path("gui.log"));
  ASSERT_EQ(echo.wait(20), 0) << echo.log() << g.log();
  EXPECT_EQ(g.wait(20), 0) << g.log();
  const std::string json = last_json_line(echo.log());
  const auto pos = json.find("\"point\":");
  ASSERT_NE(pos, std::string::npos) << json;
  const std::string point = json.substr(pos);
  EXPECT_NEAR(json_number(point, "x"), 4.0, 2.0 / view.scale());
  EXPECT_NEAR(json_number(point, "y"), 5.0, 2.0 / view.scale());
  const cv::Mat shot = cv::imread(snap);
  ASSERT_FALSE(shot.empty());
  EXPECT_EQ(shot.cols, 800);
  EXPECT_NE(g.log().find("frame(s)"), std::string::npos);
}

TEST(GuiProcess, ScreenshotShowsTheLiveStateWhereItIs) {
  // The headless GUI process draws what arrives on the topics: x_c and r_s, x_p, x_sp.
  const std::string snap = temp_path("gui_live.png");
  ChildProcess g(
      {GUI, "--headless", "--scenario", SCENARIO, "--config", PLANNER_CONFIG, "--duration", "5", "--snapshot", snap},
      temp_path("gui_live.log"));
  ChildProcess state({BILATERAL_TOPIC, "pub", "/uav/state",
                      "{pose: {pose: {position: {x: 1.0, y: 1.0, z: 1.0}, orientation: {w: 1.0}}}}", "--count", "40",
                      "--rate", "20", "--wait-match", "3"},
                     temp_path("gui_state.log"));
  ChildProcess sp({BILATERAL_TOPIC, "pub", "/uav/setpoint",
                   "{x_c: {x: 1.0, y: 1.0}, x_p: {x: 2.0, y: 2.0}, x_sp: {x: 1.4, y: 1.4}, r_s: 0.5}", "--count", "40",
                   "--rate", "20", "--wait-match", "3"},
                  temp_path("gui_sp.log"));
  ChildProcess rs(
      {BILATERAL_TOPIC, "pub", "/uav/safety_distance", "{r_s: 0.5, r_i: 0.31, r_o: 0.62, level: 7, level_count: 12}",
       "--wait-match", "3", "--keep-alive", "4"},
      temp_path("gui_rs.log"));
  ASSERT_EQ(g.wait(20), 0) << g.log();
  const cv::Mat shot = cv::imread(snap);
  ASSERT_FALSE(shot.empty());
  const gui::View view(door().bounds(), 800);
  EXPECT_TRUE(near_colour(shot, view.px(core::Vec2(2.0, 2.0)), gui::kXpRed)) << "x_p";
  EXPECT_TRUE(near_colour(shot, view.px(core::Vec2(1.4, 1.4)), gui::kXspOrange)) << "x_sp";
  EXPECT_TRUE(near_colour(shot, view.px(core::Vec2(1.5, 1.0)), gui::kRsRed)) << "r_s circle around x_c";
}

TEST(GuiProcess, WindowModeRunsOnTheOffscreenPlatform) {
  const std::string snap = temp_path("gui_window.png");
  ChildProcess g({GUI, "--scenario", SCENARIO, "--config", PLANNER_CONFIG, "--duration", "2", "--snapshot", snap},
                 temp_path("gui_window.log"), {"QT_QPA_PLATFORM=offscreen"});
  ASSERT_EQ(g.wait(30), 0) << g.log();
  const cv::Mat shot = cv::imread(snap);
  ASSERT_FALSE(shot.empty());
  // At 10 Hz for 2 s: about 20 frames (bounds wide: shared machines are slow).
  const auto p = g.log().find("gui: ");
  ASSERT_NE(p, std::string::npos) << g.log();
  EXPECT_GE(std::atoi(g.log().c_str() + p + 5), 10) << g.log();
}

namespace {
// The first click published into UAV ns's namespace (/operator/select_target), within timeout_s.
std::unique_ptr<ChildProcess> click_echo(const std::string& ns, int timeout_s, const std::string& log) {
  return std::make_unique<ChildProcess>(
      std::vector<std::string>{BILATERAL_TOPIC, "echo", "/operator/select_target", "--ns", ns, "--json", "--count", "1",
                               "--timeout", std::to_string(timeout_s)},
      temp_path(log));
}
}  // namespace

TEST(GuiProcess, AFleetGuiShowsEveryUavAndClicksGoToTheSelectedOne) {
  const gui::View view(door().bounds(), 800, gui::fleet_status_px(2));
  const cv::Point c = view.px(core::Vec2(4.0, 5.0));
  const std::string snap = temp_path("gui_fleet.png");
  auto echo2 = click_echo("/uav2", 15, "fleet_echo2.log");
  auto echo1 = click_echo("/uav1", 8, "fleet_echo1.log");
  ChildProcess g({GUI, "--headless", "--scenario", SCENARIO, "--config", PLANNER_CONFIG, "--fleet", "/uav1,/uav2",
                  "--select", "2", "--duration", "6", "--click", std::to_string(c.x) + "," + std::to_string(c.y),
                  "--click-at", "3", "--snapshot", snap},
                 temp_path("gui_fleet.log"));
  std::vector<std::unique_ptr<ChildProcess>> pubs;
  for (const auto& [ns, x, y] : {std::tuple{"/uav1", "1.0", "1.0"}, std::tuple{"/uav2", "4.0", "1.5"}}) {
    pubs.push_back(std::make_unique<ChildProcess>(
        std::vector<std::string>{
            BILATERAL_TOPIC, "pub", "/uav/state", "--ns", ns,
            std::string("{pose: {pose: {position: {x: ") + x + ", y: " + y + ", z: 1.0}, orientation: {w: 1.0}}}}",
            "--count", "80", "--rate", "20", "--wait-match", "3"},
        temp_path(std::string("fleet_state") + (ns + 1) + ".log")));
    pubs.push_back(std::make_unique<ChildProcess>(
        std::vector<std::string>{BILATERAL_TOPIC, "pub", "/uav/safety_distance", "--ns", ns,
                                 "{r_s: 0.5, r_i: 0.31, r_o: 0.62, level: 7, level_count: 12}", "--wait-match", "3",
                                 "--keep-alive", "5"},
        temp_path(std::string("fleet_rs") + (ns + 1) + ".log")));
  }
  ASSERT_EQ(echo2->wait(20), 0) << echo2->log() << g.log();
  EXPECT_NE(echo1->wait(20), 0) << "the unselected UAV gets no target: " << echo1->log();
  EXPECT_EQ(g.wait(20), 0) << g.log();
  const std::string json = last_json_line(echo2->log());
  const auto pos = json.find("\"point\":");
  ASSERT_NE(pos, std::string::npos) << json;
  EXPECT_NEAR(json_number(json.substr(pos), "x"), 4.0, 2.0 / view.scale());
  EXPECT_NEAR(json_number(json.substr(pos), "y"), 5.0, 2.0 / view.scale());
  const cv::Mat shot = cv::imread(snap);
  ASSERT_FALSE(shot.empty());
  EXPECT_EQ(shot.rows, view.size().height);
  EXPECT_TRUE(near_colour(shot, view.px(core::Vec2(1.5, 1.0)), gui::kRsRed)) << "uav1 drawn where its state says";
  EXPECT_TRUE(near_colour(shot, view.px(core::Vec2(4.5, 1.5)), gui::kRsRed)) << "uav2 drawn where its state says";
}

// With a fleet's operator station the GUI follows the station's choice (/operator/supervised,
// latched: a double tap made before the GUI started): started with UAV 1 selected, its click goes
// to UAV 2, whom the station supervises.
TEST(GuiProcess, AFleetGuiFollowsTheOperatorStationsChoice) {
  const gui::View view(door().bounds(), 800, gui::fleet_status_px(2));
  const cv::Point c = view.px(core::Vec2(4.0, 5.0));
  ChildProcess station(
      {BILATERAL_TOPIC, "pub", "/operator/supervised",
       "{index: 2, uav: /uav2, fleet_size: 2, reason: 1, switch_number: 1}", "--wait-match", "0", "--keep-alive", "20"},
      temp_path("follow_station.log"));
  auto echo2 = click_echo("/uav2", 15, "follow_echo2.log");
  auto echo1 = click_echo("/uav1", 8, "follow_echo1.log");
  ChildProcess g(
      {GUI, "--headless", "--scenario", SCENARIO, "--config", PLANNER_CONFIG, "--fleet", "/uav1,/uav2", "--select", "1",
       "--duration", "6", "--click", std::to_string(c.x) + "," + std::to_string(c.y), "--click-at", "3"},
      temp_path("follow_gui.log"));
  ASSERT_EQ(echo2->wait(20), 0) << "the click went to the station's UAV 2: " << echo2->log() << g.log();
  EXPECT_NE(echo1->wait(20), 0) << "UAV 1, selected at start, gets no target: " << echo1->log();
  EXPECT_EQ(g.wait(20), 0) << g.log();
  station.stop();
}
