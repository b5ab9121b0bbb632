// gui: the operator's screen (thesis Fig. 9) at 10 Hz or more. A left click sets a target
// (/operator/select_target); '-' / '+' lower / raise r_s one level (sent as wave-in / wave-out
// gestures, the operator's fallback to the Myo); 'q' or Esc quits. --headless renders the
// frames to PNG files instead of a window.
#include <cstdio>
#include <mutex>
#include <thread>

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
  std::string frames_dir, snapshot, click;
  bool headless = false;
  double rate = 10, duration = 0, click_at = 1.0;
  int width = 800;
  bd::ArgParser p("gui",
                  "Operator GUI (Fig. 9): map, travel weight, path, x_t, target, x_p, x_sp, r_s, velocity, warnings.\n"
                  "Left click: new target. Keys: '-' / '+' lower / raise r_s one level, 'q' / Esc quit.");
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
  p.dds_options(&opts);
  p.parse(argc, argv);
  return app::run_component("gui", [&] {
    if (!(rate >= 1 && rate <= 60)) throw bilateral::io::ConfigError("--rate", "", "must be in [1, 60] Hz");
    if (width < 200 || width > 4000) throw bilateral::io::ConfigError("--width", "", "must be in [200, 4000] px");
    int click_x = -1, click_y = -1;
    if (!click.empty() && std::sscanf(click.c_str(), "%d,%d", &click_x, &click_y) != 2) {
      throw bilateral::io::ConfigError("--click", "", "expected PX,PY");
    }
    const app::Scenario sc = app::load_scenario(scenario_file);
    const app::PlannerConfig pc = app::planner_config(bilateral::io::YamlDoc::load(config), sc);
    const core::WeightGrid weights = app::make_weight_grid(sc, pc, sc.r_o);
    const gui::View view(sc.map.bounds(), width);
    const cv::Mat background = gui::render_background(sc.map, weights, view);

    bd::Node node(opts);
    bd::Publisher<geometry_msgs::msg::PointStamped> click_pub(node, bd::topics::kSelectTarget);
    bd::Publisher<bilateral_msgs::msg::Gesture> gesture_pub(node, bd::topics::kGesture);
    std::mutex m;
    gui::GuiState st;
    st.levels = sc.levels;
    uint32_t gestures = 0;
    bd::Subscriber<nav_msgs::msg::Odometry> state_sub(node, bd::topics::kState, [&](const nav_msgs::msg::Odometry& o) {
      const core::UavState u = app::from_odometry(o);
      std::lock_guard<std::mutex> l(m);
      st.x_c = u.position.head<2>();
      st.velocity = u.velocity.head<2>();
    });
    bd::Subscriber<nav_msgs::msg::Path> path_sub(node, bd::topics::kPath, [&](const nav_msgs::msg::Path& pm) {
      std::lock_guard<std::mutex> l(m);
      st.path = app::from_path(pm);
    });
    bd::Subscriber<bilateral_msgs::msg::Setpoint> sp_sub(node, bd::topics::kSetpoint,
                                                         [&](const bilateral_msgs::msg::Setpoint& s) {
                                                           std::lock_guard<std::mutex> l(m);
                                                           st.x_p = app::vec2(s.x_p());
                                                           st.x_sp = app::vec2(s.x_sp());
                                                           st.blocked = s.blocked();
                                                           st.hover = s.hover();
                                                         });
    bd::Subscriber<bilateral_msgs::msg::SafetyDistance> rs_sub(node, bd::topics::kSafetyDistance,
                                                               [&](const bilateral_msgs::msg::SafetyDistance& r) {
                                                                 std::lock_guard<std::mutex> l(m);
                                                                 if (!core::RsLimits{sc.r_i, sc.r_o}.accepts(r.r_s()))
                                                                   return;  // the executor refuses it: not in force
                                                                 st.r_s = r.r_s();
                                                                 st.level = r.level();
                                                               });
    bd::Subscriber<geometry_msgs::msg::PointStamped> target_sub(node, bd::topics::kTarget,
                                                                [&](const geometry_msgs::msg::PointStamped& t) {
                                                                  std::lock_guard<std::mutex> l(m);
                                                                  st.target = app::vec2(t.point());
                                                                });
    bd::Subscriber<bilateral_msgs::msg::Warning> warn_sub(node, bd::topics::kWarning,
                                                          [&](const bilateral_msgs::msg::Warning& w) {
                                                            std::lock_guard<std::mutex> l(m);
                                                            st.status = w.source() + ": " + w.text();
                                                          });

    auto on_click = [&](int x, int y) {
      const core::Vec2 q = view.world(x, y);
      if (!sc.map.bounds().contains(q)) return;
      geometry_msgs::msg::PointStamped ps;
      ps.header(app::header());
      ps.point(app::point(q));
      click_pub.publish(ps);
      LOG_INFO("clicked target (" << q.x() << ", " << q.y() << ")");
    };
    auto step = [&](bool down) {  // a wave gesture and back to rest, as a Myo would send
      for (uint8_t g : {down ? GC::WAVE_IN : GC::WAVE_OUT, GC::REST}) {
        bilateral_msgs::msg::Gesture ge;
        ge.header(app::header());
        ge.gesture(g);
        ge.event_number(++gestures);
        ge.source("gui");
        gesture_pub.publish(ge);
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
        frame = gui::render_frame(background, view, st);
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
