// gui: the operator's screen (thesis Fig. 9) at 10 Hz or more. A left click sets a target
// (/operator/select_target); '-' / '+' lower / raise r_s one level (sent as wave-in / wave-out
// gestures, the operator's fallback to the Myo); 'q' or Esc quits. --headless renders the
// frames to PNG files instead of a window. With --fleet NS,NS,... it shows every UAV of a fleet
// (each run under its namespace, launch_scripts/fleet_experiment.sh) in one map, and the
// operator supervises one of them at a time: keys '1'..'9' select it, and the click and the
// r_s keys go to the selected UAV's namespace. With a fleet's operator station
// (supervision_router) the selection is the station's: the GUI follows /operator/supervised (a
// double tap) and its keys ask for a UAV on /operator/supervise.
#include <cstdio>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include <opencv2/highgui.hpp>
#include <opencv2/imgcodecs.hpp>

#include "bilateral_app/component.hpp"
#include "bilateral_app/convert.hpp"
#include "bilateral_app/params.hpp"
#include "bilateral_core/safety_limits.hpp"
#include "bilateral_dds/pubsub.hpp"
#include "bilateral_gui/render.hpp"

namespace bd = bilateral::dds;
namespace app = bilateral::app;
namespace core = bilateral::core;
namespace gui = bilateral::gui;
namespace GC = bilateral_msgs::msg::Gesture_Constants;

int main(int argc, char** argv) {
  bd::NodeOptions opts;
  opts.name = "gui";
  std::string scenario_file = app::default_scenario(), config = app::default_config("path_generator");
  std::string frames_dir, snapshot, click, fleet;
  bool headless = false;
  double rate = 10, duration = 0, click_at = 1.0;
  int width = 800, select = 1;
  bd::ArgParser p("gui",
                  "Operator GUI (Fig. 9): map, travel weight, path, x_t, target, x_p, x_sp, r_s, velocity, warnings.\n"
                  "Left click: new target. Keys: '-' / '+' lower / raise r_s one level, 'q' / Esc quit;\n"
                  "with --fleet, '1'..'9' select the UAV they go to.");
  p.option("--scenario", "FILE", "scenario: the map (default " + scenario_file + ")", &scenario_file);
  p.option("--config", "FILE", "path_generator parameters for the travel-weight shading (default " + config + ")",
           &config);
  p.option("--rate", "HZ", "frame rate (default 10)", &rate);
  p.option("--width", "PX", "window width (default 800)", &width);
  p.flag("--headless", "no window: render frames to files (--frames-dir, --snapshot)", &headless);
  p.option("--frames-dir", "DIR", "write every frame as DIR/frame_NNNNN.png", &frames_dir);
  p.option("--snapshot", "FILE", "write the last frame as a PNG on exit", &snapshot);
  p.option("--duration", "SECONDS", "quit after this long (default: until closed or Ctrl-C)", &duration);
  p.option("--click", "PX,PY", "headless: a synthetic left click at this pixel (after --click-at seconds)", &click);
  p.option("--click-at", "SECONDS", "when the synthetic click happens (default 1)", &click_at);
  p.option("--fleet", "NS,NS,...",
           "show every UAV of a fleet, each run under its namespace (e.g. /uav1,/uav2): keys 1-9 select the "
           "one the clicks and r_s keys go to (not with --ns)",
           &fleet);
  p.option("--select", "K", "with --fleet: the UAV selected at start, 1 to N (default 1)", &select);
  p.dds_options(&opts);
  p.parse(argc, argv);
  return app::run_component("gui", [&] {
    if (!(rate >= 1 && rate <= 60)) throw bilateral::io::ConfigError("--rate", "", "must be in [1, 60] Hz");
    if (width < 200 || width > 4000) throw bilateral::io::ConfigError("--width", "", "must be in [200, 4000] px");
    int click_x = -1, click_y = -1;
    if (!click.empty() && std::sscanf(click.c_str(), "%d,%d", &click_x, &click_y) != 2) {
      throw bilateral::io::ConfigError("--click", "", "expected PX,PY");
    }
    // The UAVs shown: one (the topics as named, under the process's own --ns), or a fleet's,
    // each under its namespace (the topic names then carry it; the process has none).
    std::vector<std::string> prefixes;
    if (fleet.empty()) {
      prefixes.push_back("");
    } else {
      if (!opts.ns.empty()) throw bilateral::io::ConfigError("--fleet", "", "excludes --ns (it names the namespaces)");
      prefixes = app::fleet_namespaces("--fleet", fleet);
      if (prefixes.size() > 9) throw bilateral::io::ConfigError("--fleet", "", "at most 9 UAVs (keys 1-9)");
      if (select < 1 || select > static_cast<int>(prefixes.size()))
        throw bilateral::io::ConfigError("--select", "", "must be in [1, " + std::to_string(prefixes.size()) + "]");
    }
    const app::Scenario sc = app::load_scenario(scenario_file);
    const app::PlannerConfig pc = app::planner_config(bilateral::io::YamlDoc::load(config), sc);
    const core::WeightGrid weights = app::make_weight_grid(sc, pc, sc.r_o);
    const bool many = !fleet.empty();
    const gui::View view(sc.map.bounds(), width, many ? gui::fleet_status_px(prefixes.size()) : 28);
    const cv::Mat background = gui::render_background(sc.map, weights, view);

    bd::Node node(opts);
    std::mutex m;
    std::vector<gui::FleetMember> shown(prefixes.size());
    std::size_t selected = many ? static_cast<std::size_t>(select - 1) : 0;
    uint32_t gestures = 0;
    // Per UAV: its subscriptions and the operator's two publishers into its namespace.
    struct Ports {
      std::unique_ptr<bd::Publisher<geometry_msgs::msg::PointStamped>> click;
      std::unique_ptr<bd::Publisher<bilateral_msgs::msg::Gesture>> gesture;
      std::unique_ptr<bd::Subscriber<nav_msgs::msg::Odometry>> state;
      std::unique_ptr<bd::Subscriber<nav_msgs::msg::Path>> path;
      std::unique_ptr<bd::Subscriber<bilateral_msgs::msg::Setpoint>> setpoint;
      std::unique_ptr<bd::Subscriber<bilateral_msgs::msg::SafetyDistance>> safety_distance;
      std::unique_ptr<bd::Subscriber<geometry_msgs::msg::PointStamped>> target;
      std::unique_ptr<bd::Subscriber<bilateral_msgs::msg::Warning>> warning;
    };
    std::vector<Ports> ports(prefixes.size());
    for (std::size_t k = 0; k < prefixes.size(); ++k) {
      const std::string& ns = prefixes[k];
      shown[k].name = many ? ns.substr(1) : std::string();
      shown[k].state.levels = sc.levels;
      gui::GuiState& st = shown[k].state;
      auto topic = [&](const auto& t) { return ns + t.name; };
      Ports& pk = ports[k];
      pk.click = std::make_unique<bd::Publisher<geometry_msgs::msg::PointStamped>>(
          node, topic(bd::topics::kSelectTarget), bd::topics::kSelectTarget.qos);
      pk.gesture = std::make_unique<bd::Publisher<bilateral_msgs::msg::Gesture>>(node, topic(bd::topics::kGesture),
                                                                                 bd::topics::kGesture.qos);
      pk.state = std::make_unique<bd::Subscriber<nav_msgs::msg::Odometry>>(
          node, topic(bd::topics::kState), bd::topics::kState.qos, [&](const nav_msgs::msg::Odometry& o) {
            const core::UavState u = app::from_odometry(o);
            std::lock_guard<std::mutex> l(m);
            st.x_c = u.position.head<2>();
            st.velocity = u.velocity.head<2>();
          });
      pk.path = std::make_unique<bd::Subscriber<nav_msgs::msg::Path>>(
          node, topic(bd::topics::kPath), bd::topics::kPath.qos, [&](const nav_msgs::msg::Path& pm) {
            std::lock_guard<std::mutex> l(m);
            st.path = app::from_path(pm);
          });
      pk.setpoint = std::make_unique<bd::Subscriber<bilateral_msgs::msg::Setpoint>>(
          node, topic(bd::topics::kSetpoint), bd::topics::kSetpoint.qos, [&](const bilateral_msgs::msg::Setpoint& s) {
            std::lock_guard<std::mutex> l(m);
            st.x_p = app::vec2(s.x_p());
            st.x_sp = app::vec2(s.x_sp());
            st.blocked = s.blocked();
            st.hover = s.hover();
          });
      pk.safety_distance = std::make_unique<bd::Subscriber<bilateral_msgs::msg::SafetyDistance>>(
          node, topic(bd::topics::kSafetyDistance), bd::topics::kSafetyDistance.qos,
          [&](const bilateral_msgs::msg::SafetyDistance& r) {
            std::lock_guard<std::mutex> l(m);
            if (!core::RsLimits{sc.r_i, sc.r_o}.accepts(r.r_s())) return;  // the executor refuses it: not in force
            st.r_s = r.r_s();
            st.level = r.level();
          });
      pk.target = std::make_unique<bd::Subscriber<geometry_msgs::msg::PointStamped>>(
          node, topic(bd::topics::kTarget), bd::topics::kTarget.qos, [&](const geometry_msgs::msg::PointStamped& t) {
            std::lock_guard<std::mutex> l(m);
            st.target = app::vec2(t.point());
          });
      pk.warning = std::make_unique<bd::Subscriber<bilateral_msgs::msg::Warning>>(
          node, topic(bd::topics::kWarning), bd::topics::kWarning.qos, [&](const bilateral_msgs::msg::Warning& w) {
            std::lock_guard<std::mutex> l(m);
            st.status = w.source() + ": " + w.text();
          });
    }

    // A fleet's operator station (supervision_router) says which UAV the devices serve: the GUI
    // follows it, and its keys 1-9 ask the station for the UAV they name.
    std::unique_ptr<bd::Subscriber<bilateral_msgs::msg::SupervisedUav>> station_choice;
    std::unique_ptr<bd::Publisher<bilateral_msgs::msg::SupervisedUav>> station_request;
    if (many) {
      station_choice = std::make_unique<bd::Subscriber<bilateral_msgs::msg::SupervisedUav>>(
          node, bd::topics::kSupervised.name, bd::topics::kSupervised.qos,
          [&](const bilateral_msgs::msg::SupervisedUav& s) {
            if (s.index() < 1 || s.index() > shown.size() || s.fleet_size() != shown.size()) {
              LOG_WARN("the station supervises UAV " << int(s.index()) << " of " << int(s.fleet_size())
                                                     << ", this GUI shows " << shown.size() << ": not followed");
              return;
            }
            std::lock_guard<std::mutex> l(m);
            selected = s.index() - 1u;
          });
      station_request = std::make_unique<bd::Publisher<bilateral_msgs::msg::SupervisedUav>>(
          node, bd::topics::kSupervise.name, bd::topics::kSupervise.qos);
    }

    auto on_click = [&](int x, int y) {
      const core::Vec2 q = view.world(x, y);
      if (!sc.map.bounds().contains(q)) return;
      geometry_msgs::msg::PointStamped ps;
      ps.header(app::header());
      ps.point(app::point(q));
      std::size_t to;
      {
        std::lock_guard<std::mutex> l(m);
        to = selected;
      }
      ports[to].click->publish(ps);
      LOG_INFO("clicked target (" << q.x() << ", " << q.y() << ")" << (many ? " for " + shown[to].name : ""));
    };
    auto step = [&](bool down) {  // a wave gesture and back to rest, as a Myo would send
      for (uint8_t g : {down ? GC::WAVE_IN : GC::WAVE_OUT, GC::REST}) {
        bilateral_msgs::msg::Gesture ge;
        ge.header(app::header());
        ge.gesture(g);
        ge.event_number(++gestures);
        ge.source("gui");
        ports[selected].gesture->publish(ge);
      }
    };
    const std::string window = "bilateral supervisory control";
    if (!headless) {
      cv::namedWindow(window, cv::WINDOW_AUTOSIZE);
      cv::setMouseCallback(
          window,
          [](int event, int x, int y, int, void* user) {
            if (event == cv::EVENT_LBUTTONDOWN) (*static_cast<decltype(on_click)*>(user))(x, y);
          },
          &on_click);
    }
    const auto start = std::chrono::steady_clock::now();
    const auto period = std::chrono::microseconds(static_cast<int64_t>(1e6 / rate));
    auto next = start;
    cv::Mat frame;
    int n = 0;
    bool clicked = false;
    while (!bd::shutdown_requested()) {
      const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (duration > 0 && t >= duration) break;
      {
        std::lock_guard<std::mutex> l(m);
        frame = many ? gui::render_fleet_frame(background, view, shown, selected)
                     : gui::render_frame(background, view, shown[0].state);
      }
      if (!frames_dir.empty()) {
        char name[64];
        std::snprintf(name, sizeof name, "/frame_%05d.png", n);
        cv::imwrite(frames_dir + name, frame);
      }
      ++n;
      if (headless) {
        if (click_x >= 0 && !clicked && t >= click_at) {
          on_click(click_x, click_y);
          clicked = true;
        }
        next += period;
        std::this_thread::sleep_until(next);
      } else {
        cv::imshow(window, frame);
        const int key = cv::waitKey(std::max(1, static_cast<int>(period.count() / 1000)));
        if (key == 'q' || key == 27) break;
        if (key == '-' || key == '_') step(true);
        if (key == '+' || key == '=') step(false);
        if (many && key >= '1' && key < '1' + static_cast<int>(shown.size())) {
          {
            std::lock_guard<std::mutex> l(m);
            selected = static_cast<std::size_t>(key - '1');
          }
          bilateral_msgs::msg::SupervisedUav r;
          r.header(app::header());
          r.index(static_cast<uint8_t>(key - '0'));
          r.uav(prefixes[static_cast<std::size_t>(key - '1')]);
          r.fleet_size(static_cast<uint8_t>(shown.size()));
          r.reason(bilateral_msgs::msg::SupervisedUav_Constants::BY_GUI);
          station_request->publish(r);  // the devices follow, where a station runs
        }
      }
    }
    if (!snapshot.empty() && !frame.empty() && !cv::imwrite(snapshot, frame)) {
      throw std::runtime_error("cannot write " + snapshot);
    }
    std::fprintf(stderr, "gui: %d frame(s) in %.1f s\n", n,
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    bd::wait_for_shutdown(std::chrono::milliseconds(300));  // let a last click reach its reader
    return 0;
  });
}
