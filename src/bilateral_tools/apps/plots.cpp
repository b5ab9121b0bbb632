// bilateral_plots: the thesis's Fig. 11 and Fig. 12 as PNG from any recording.
//   Fig. 11: the 2D trajectory coloured by time (blue -> red), the path dashed, the obstacles,
//            a circle of the closest approach (red) and one of the UAV's size (blue).
//   Fig. 12: x(t), y(t) with the setpoint, d_obs(x_c) with r_s, and the haptic feedback signal,
//            from the moment the first target was set.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "bilateral_app/scenario.hpp"
#include "bilateral_dds/args.hpp"
#include "bilateral_dds/cdr.hpp"
#include "bilateral_mcap/mcap.hpp"
#include "bilateral_msgs/reflection.hpp"

namespace app = bilateral::app;
namespace core = bilateral::core;

namespace {
template <class T>
bool decode(const std::vector<uint8_t>& bytes, T& msg) {
  return bilateral::dds::from_cdr(bytes, msg);
}

struct Sample {
  double t, v;
};
struct Series {
  std::string name;
  cv::Scalar colour;
  std::vector<Sample> s;
  bool steps = false;
};

const cv::Scalar kBlack(0, 0, 0), kGrey(180, 180, 180), kRed(0, 0, 220), kBlue(220, 80, 0), kGreen(0, 150, 0),
    kOrange(0, 140, 255);

void panel(cv::Mat& img, cv::Rect r, const std::string& title, const std::vector<Series>& series, double t_end,
           const std::string& unit) {
  cv::rectangle(img, r, kBlack, 1);
  double lo = 1e300, hi = -1e300;
  for (const auto& s : series)
    for (const auto& p : s.s) {
      lo = std::min(lo, p.v);
      hi = std::max(hi, p.v);
    }
  if (!(hi > lo)) {
    lo -= 0.5;
    hi += 0.5;
  }
  const double pad = 0.08 * (hi - lo);
  lo -= pad;
  hi += pad;
  auto px = [&](double t, double v) {
    return cv::Point(r.x + static_cast<int>((t / t_end) * r.width), r.y + r.height - static_cast<int>((v - lo) / (hi - lo) * r.height));
  };
  for (int k = 0; k <= 4; ++k) {  // value grid and labels
    const double v = lo + (hi - lo) * k / 4.0;
    cv::line(img, px(0, v), px(t_end, v), kGrey, 1);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", v);
    cv::putText(img, buf, px(0, v) + cv::Point(-58, 4), cv::FONT_HERSHEY_SIMPLEX, 0.4, kBlack, 1, cv::LINE_AA);
  }
  for (double t = 0; t <= t_end + 1e-9; t += std::max(1.0, std::round(t_end / 10))) {  // time ticks
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.0f", t);
    cv::line(img, px(t, lo), px(t, lo) + cv::Point(0, 4), kBlack, 1);
    cv::putText(img, buf, px(t, lo) + cv::Point(-6, 18), cv::FONT_HERSHEY_SIMPLEX, 0.4, kBlack, 1, cv::LINE_AA);
  }
  cv::putText(img, title + " [" + unit + "]", cv::Point(r.x + 6, r.y + 16), cv::FONT_HERSHEY_SIMPLEX, 0.5, kBlack, 1,
              cv::LINE_AA);
  int legend_x = r.x + r.width - 10;
  for (auto it = series.rbegin(); it != series.rend(); ++it) {
    const int w = 12 + 8 * static_cast<int>(it->name.size());
    legend_x -= w;
    cv::line(img, cv::Point(legend_x, r.y + 12), cv::Point(legend_x + 10, r.y + 12), it->colour, 2);
    cv::putText(img, it->name, cv::Point(legend_x + 12, r.y + 16), cv::FONT_HERSHEY_SIMPLEX, 0.4, kBlack, 1, cv::LINE_AA);
    for (std::size_t k = 1; k < it->s.size(); ++k) {
      const auto& a = it->s[k - 1];
      const auto& b = it->s[k];
      if (it->steps) {
        cv::line(img, px(a.t, a.v), px(b.t, a.v), it->colour, 2, cv::LINE_AA);
        cv::line(img, px(b.t, a.v), px(b.t, b.v), it->colour, 2, cv::LINE_AA);
      } else {
        cv::line(img, px(a.t, a.v), px(b.t, b.v), it->colour, 2, cv::LINE_AA);
      }
    }
  }
}
}  // namespace

int main(int argc, char** argv) {
  std::string recording, scenario_file, out_dir = ".";
  bilateral::dds::ArgParser p("bilateral_plots",
                              "Fig. 11 (trajectory) and Fig. 12 (x, y, d_obs and r_s, feedback over time) as PNG\n"
                              "from a recording; obstacles from the scenario file.");
  p.positional("RECORDING", "an MCAP file written by the recorder", &recording);
  p.option("--scenario", "FILE", "scenario the run used (required: the obstacles)", &scenario_file);
  p.option("--out", "DIR", "where fig11_trajectory.png and fig12_time.png go (default .)", &out_dir);
  p.parse(argc, argv);
  try {
    if (scenario_file.empty()) throw std::invalid_argument("--scenario is required (the obstacles are drawn from it)");
    const app::Scenario sc = app::load_scenario(scenario_file);
    const auto rec = bilateral::mcap::read_file(recording);
    if (rec.messages.empty()) throw std::runtime_error("'" + recording + "' holds no messages (" + rec.error + ")");
    std::map<uint16_t, std::string> topic;
    for (const auto& c : rec.channels) topic[c.id] = c.topic;
    std::vector<std::pair<double, core::Vec2>> traj;
    std::vector<core::Vec2> path;
    Series x{"x", kBlue, {}}, y{"y", kBlue, {}}, xsp{"x_sp", kOrange, {}}, ysp{"y_sp", kOrange, {}};
    Series dobs{"d_obs(x_c)", kBlue, {}}, rs{"r_s", kRed, {}, true}, fb{"haptic", kRed, {}, true};
    double t0 = -1;
    for (const auto& m : rec.messages) {
      if (topic[m.channel_id] == "/uav/target" && t0 < 0) t0 = m.log_time * 1e-9;
    }
    if (t0 < 0) t0 = rec.messages.front().log_time * 1e-9;
    double t_end = 0;
    std::vector<double> cues, reached;
    for (const auto& m : rec.messages) {
      const double t = m.log_time * 1e-9 - t0;
      const std::string& tp = topic[m.channel_id];
      if (t < 0) {  // the state before the target: only r_s and the path carry over
        bilateral_msgs::msg::SafetyDistance s;
        if (tp == "/uav/safety_distance" && decode(m.data, s)) rs.s = {{0.0, s.r_s()}};
        continue;
      }
      if (tp == "/uav/state") {
        nav_msgs::msg::Odometry o;
        if (!decode(m.data, o)) continue;
        const core::Vec2 q(o.pose().pose().position().x(), o.pose().pose().position().y());
        traj.push_back({t, q});
        x.s.push_back({t, q.x()});
        y.s.push_back({t, q.y()});
        dobs.s.push_back({t, sc.map.d_obs(q)});
        t_end = std::max(t_end, t);
      } else if (tp == "/uav/path") {
        nav_msgs::msg::Path pm;
        if (!decode(m.data, pm)) continue;
        path.clear();
        for (const auto& ps : pm.poses()) path.push_back({ps.pose().position().x(), ps.pose().position().y()});
      } else if (tp == "/uav/setpoint") {
        bilateral_msgs::msg::Setpoint s;
        if (!decode(m.data, s)) continue;
        xsp.s.push_back({t, s.x_sp().x()});
        ysp.s.push_back({t, s.x_sp().y()});
      } else if (tp == "/uav/safety_distance") {
        bilateral_msgs::msg::SafetyDistance s;
        if (decode(m.data, s)) rs.s.push_back({t, s.r_s()});
      } else if (tp == "/operator/haptic") {
        cues.push_back(t);
      } else if (tp == "/uav/warning") {
        bilateral_msgs::msg::Warning w;
        if (decode(m.data, w) && w.active() && w.code() == bilateral_msgs::msg::Warning_Constants::TARGET_REACHED) {
          reached.push_back(t);
        }
      }
    }
    if (traj.empty()) throw std::runtime_error("no /uav/state in '" + recording + "'");
    if (!rs.s.empty()) rs.s.push_back({t_end, rs.s.back().v});
    fb.s.push_back({0, 0});
    for (double c : cues) {  // each cue: the 1 s pattern on the armband
      fb.s.push_back({c, 1});
      fb.s.push_back({c + 1.0, 0});
    }
    fb.s.push_back({t_end, 0});

    // Fig. 11
    const auto& b = sc.map.bounds();
    const int W = 800, margin = 40;
    const double scale = (W - 2 * margin) / std::max(b.max.x() - b.min.x(), b.max.y() - b.min.y());
    const int H = static_cast<int>((b.max.y() - b.min.y()) * scale) + 2 * margin + 30;
    cv::Mat fig(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
    auto px = [&](const core::Vec2& q) {
      return cv::Point(margin + static_cast<int>((q.x() - b.min.x()) * scale),
                       H - 30 - margin - static_cast<int>((q.y() - b.min.y()) * scale));
    };
    for (const auto& s : sc.map.segments()) cv::line(fig, px(s.a), px(s.b), kBlack, 3, cv::LINE_AA);
    for (std::size_t k = 1; k < path.size(); k += 2) cv::line(fig, px(path[k - 1]), px(path[k]), kRed, 2, cv::LINE_AA);
    std::size_t closest = 0;
    for (std::size_t k = 0; k < traj.size(); ++k) {
      if (sc.map.d_obs(traj[k].second) < sc.map.d_obs(traj[closest].second)) closest = k;
      if (k == 0) continue;
      const double f = traj[k].first / std::max(1e-9, t_end);
      cv::line(fig, px(traj[k - 1].second), px(traj[k].second), cv::Scalar(255 * (1 - f), 0, 255 * f), 3, cv::LINE_AA);
    }
    const core::Vec2 c = traj[closest].second;
    const double d_min = sc.map.d_obs(c);
    cv::circle(fig, px(c), static_cast<int>(d_min * scale), kRed, 2, cv::LINE_AA);
    cv::circle(fig, px(c), static_cast<int>(sc.uav_radius * scale), kBlue, 2, cv::LINE_AA);
    char caption[160];
    std::snprintf(caption, sizeof caption, "closest approach %.3f m (red), UAV radius %.2f m (blue); path dashed; %.1f s",
                  d_min, sc.uav_radius, t_end);
    cv::putText(fig, caption, cv::Point(margin, H - 12), cv::FONT_HERSHEY_SIMPLEX, 0.5, kBlack, 1, cv::LINE_AA);
    const std::string f11 = out_dir + "/fig11_trajectory.png", f12 = out_dir + "/fig12_time.png";
    if (!cv::imwrite(f11, fig)) throw std::runtime_error("cannot write " + f11);

    // Fig. 12
    cv::Mat t12(1000, 1000, CV_8UC3, cv::Scalar(255, 255, 255));
    const int left = 80, w = 890, h = 200;
    panel(t12, cv::Rect(left, 20, w, h), "x", {x, xsp}, t_end, "m");
    panel(t12, cv::Rect(left, 260, w, h), "y", {y, ysp}, t_end, "m");
    panel(t12, cv::Rect(left, 500, w, h), "d_obs(x_c) and r_s", {dobs, rs}, t_end, "m");
    panel(t12, cv::Rect(left, 740, w, h), "feedback signal", {fb}, t_end, "on/off");
    // The reach events (TARGET_REACHED on /uav/warning) as vertical lines through every panel.
    for (double tr : reached) {
      const int xr = left + static_cast<int>(std::min(1.0, tr / std::max(1e-9, t_end)) * w);
      for (int y0 = 20; y0 < 940; y0 += 12) cv::line(t12, cv::Point(xr, y0), cv::Point(xr, y0 + 6), kGreen, 2);
      cv::putText(t12, "target reached", cv::Point(std::max(left, xr - 130), 955), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                  kGreen, 1, cv::LINE_AA);
    }
    cv::putText(t12, "t [s] since the target was set", cv::Point(left + w / 2 - 120, 990), cv::FONT_HERSHEY_SIMPLEX, 0.5,
                kBlack, 1, cv::LINE_AA);
    if (!cv::imwrite(f12, t12)) throw std::runtime_error("cannot write " + f12);
    std::printf("{\"fig11\":\"%s\",\"fig12\":\"%s\",\"states\":%zu,\"closest_approach_m\":%.3f,\"haptic_cues\":%zu,"
                "\"duration_s\":%.2f,\"reach_events\":%zu,\"first_reach_s\":%.2f}\n",
                f11.c_str(), f12.c_str(), traj.size(), d_min, cues.size(), t_end, reached.size(),
                reached.empty() ? -1.0 : reached.front());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bilateral_plots: error: %s\n", e.what());
    return 2;
  }
}
