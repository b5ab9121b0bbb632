// bilateral_plots: the thesis's Fig. 11 and Fig. 12 as PNG from any recording.
//   Fig. 11: the room with metric axes, the walls, the path (dashed), the flown trajectory
//            coloured by time (colour bar), the r_s band along it, the closest approach and
//            the UAV's size, and markers where help was requested and where r_s changed.
//   Fig. 12: x(t) and y(t) with the setpoint, d_obs(x_c) with r_s, the haptic feedback signal
//            and an event strip (help requests, gestures, target reached) on one shared time
//            axis from the moment the first target was set.
// Axes use nice ticks (1, 2, 2.5, 5 x 10^k) with units; legends sit outside the data.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "bilateral_app/scenario.hpp"
#include "bilateral_dds/args.hpp"
#include "bilateral_dds/cdr.hpp"
#include "bilateral_dds/topics.hpp"
#include "bilateral_mcap/mcap.hpp"
#include "bilateral_msgs/reflection.hpp"
#include "bilateral_plots/axes.hpp"

namespace app = bilateral::app;
namespace core = bilateral::core;
namespace bp = bilateral::plots;
namespace T = bilateral::dds::topics;
namespace WC = bilateral_msgs::msg::Warning_Constants;
namespace GC = bilateral_msgs::msg::Gesture_Constants;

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
struct Event {
  double t;
  core::Vec2 where;
  std::string label;
};

const cv::Scalar kBlack(0, 0, 0), kGrey(200, 200, 200), kRed(0, 0, 220), kBlue(220, 80, 0), kGreen(0, 150, 0),
    kOrange(0, 140, 255), kMagenta(200, 0, 200), kWhite(255, 255, 255);
const int kFont = cv::FONT_HERSHEY_SIMPLEX;

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale = 0.45, cv::Scalar c = kBlack) {
  cv::putText(img, s, at, kFont, scale, c, 1, cv::LINE_AA);
}
int text_width(const std::string& s, double scale = 0.45) {
  int base = 0;
  return cv::getTextSize(s, kFont, scale, 1, &base).width;
}
void dashed(cv::Mat& img, cv::Point a, cv::Point b, cv::Scalar c, int thickness, int on = 8, int off = 6) {
  const double len = std::hypot(b.x - a.x, b.y - a.y);
  for (double s = 0; s < len; s += on + off) {
    const double e = std::min(len, s + on);
    cv::line(img, a + (b - a) * (s / len), a + (b - a) * (e / len), c, thickness, cv::LINE_AA);
  }
}
cv::Scalar time_colour(double f) { return cv::Scalar(255 * (1 - f), 0, 255 * f); }  // blue -> red

// One panel of Fig. 12 on the shared time ticks; the legend to its right, outside the data.
void panel(cv::Mat& img, cv::Rect r, const std::string& title, const std::vector<Series>& series, const bp::Ticks& tt,
           const std::string& unit, bool time_labels) {
  double lo = 1e300, hi = -1e300;
  for (const auto& s : series)
    for (const auto& p : s.s) {
      lo = std::min(lo, p.v);
      hi = std::max(hi, p.v);
    }
  if (lo > hi) lo = hi = 0;
  const bp::Ticks vt = bp::nice_ticks(lo, hi, 4);
  auto px = [&](double t, double v) {
    return cv::Point(r.x + static_cast<int>((t - tt.lo) / (tt.hi - tt.lo) * r.width),
                     r.y + r.height - static_cast<int>((v - vt.lo) / (vt.hi - vt.lo) * r.height));
  };
  for (double v : vt.values) {
    cv::line(img, px(tt.lo, v), px(tt.hi, v), kGrey, 1);
    const std::string l = vt.label(v);
    text(img, l, px(tt.lo, v) + cv::Point(-8 - text_width(l), 5));
  }
  for (double t : tt.values) {
    cv::line(img, px(t, vt.lo), px(t, vt.hi), kGrey, 1);
    if (time_labels) text(img, tt.label(t), px(t, vt.lo) + cv::Point(-text_width(tt.label(t)) / 2, 18));
  }
  cv::rectangle(img, r, kBlack, 1);
  text(img, title + " [" + unit + "]", cv::Point(r.x, r.y - 8), 0.5);
  int ly = r.y + 14;
  for (const auto& s : series) {
    cv::line(img, cv::Point(r.x + r.width + 12, ly - 4), cv::Point(r.x + r.width + 32, ly - 4), s.colour, 2);
    text(img, s.name, cv::Point(r.x + r.width + 38, ly));
    ly += 18;
    for (std::size_t k = 1; k < s.s.size(); ++k) {
      const auto& a = s.s[k - 1];
      const auto& b = s.s[k];
      if (s.steps) {
        cv::line(img, px(a.t, a.v), px(b.t, a.v), s.colour, 2, cv::LINE_AA);
        cv::line(img, px(b.t, a.v), px(b.t, b.v), s.colour, 2, cv::LINE_AA);
      } else {
        cv::line(img, px(a.t, a.v), px(b.t, b.v), s.colour, 2, cv::LINE_AA);
      }
    }
  }
}

std::string gesture_name(int g) {
  switch (g) {
    case GC::FIST:
      return "fist";
    case GC::WAVE_IN:
      return "wave-in";
    case GC::WAVE_OUT:
      return "wave-out";
    case GC::FINGERS_SPREAD:
      return "spread";
    case GC::DOUBLE_TAP:
      return "tap";
    default:
      return "rest";
  }
}
}  // namespace

int main(int argc, char** argv) {
  std::string recording, scenario_file, out_dir = ".";
  bilateral::dds::ArgParser p("bilateral_plots",
                              "Fig. 11 (trajectory) and Fig. 12 (x, y, d_obs and r_s, feedback and events over time)\n"
                              "as PNG from a recording; obstacles from the scenario file.");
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

    // ---- the recording as series and events, time from the first target
    std::vector<std::pair<double, core::Vec2>> traj;
    std::vector<core::Vec2> path;
    Series x{"x", kBlue, {}}, y{"y", kBlue, {}}, xsp{"x_sp", kOrange, {}}, ysp{"y_sp", kOrange, {}};
    Series dobs{"d_obs(x_c)", kBlue, {}}, rs{"r_s", kRed, {}, true}, fb{"haptic", kRed, {}, true};
    double t0 = -1;
    for (const auto& m : rec.messages) {
      if (topic[m.channel_id] == T::kTarget.name && t0 < 0) t0 = m.log_time * 1e-9;
    }
    if (t0 < 0) t0 = rec.messages.front().log_time * 1e-9;
    double t_end = 0;
    std::vector<double> cues;
    std::vector<Event> help, reached, rs_changes, gestures;
    core::Vec2 last_pos = sc.start.head<2>();
    for (const auto& m : rec.messages) {
      const double t = m.log_time * 1e-9 - t0;
      const std::string& tp = topic[m.channel_id];
      if (t < 0) {  // the state before the target: only r_s and the path carry over
        bilateral_msgs::msg::SafetyDistance s;
        if (tp == T::kSafetyDistance.name && decode(m.data, s)) rs.s = {{0.0, s.r_s()}};
        continue;
      }
      if (tp == T::kState.name) {
        nav_msgs::msg::Odometry o;
        if (!decode(m.data, o)) continue;
        const core::Vec2 q(o.pose().pose().position().x(), o.pose().pose().position().y());
        traj.push_back({t, q});
        last_pos = q;
        x.s.push_back({t, q.x()});
        y.s.push_back({t, q.y()});
        dobs.s.push_back({t, sc.map.d_obs(q)});
        t_end = std::max(t_end, t);
      } else if (tp == T::kPath.name) {
        nav_msgs::msg::Path pm;
        if (!decode(m.data, pm)) continue;
        path.clear();
        for (const auto& ps : pm.poses()) path.push_back({ps.pose().position().x(), ps.pose().position().y()});
      } else if (tp == T::kSetpoint.name) {
        bilateral_msgs::msg::Setpoint s;
        if (!decode(m.data, s)) continue;
        xsp.s.push_back({t, s.x_sp().x()});
        ysp.s.push_back({t, s.x_sp().y()});
      } else if (tp == T::kSafetyDistance.name) {
        bilateral_msgs::msg::SafetyDistance s;
        if (!decode(m.data, s) || !(s.r_s() >= sc.r_i - 1e-9 && s.r_s() <= sc.r_o + 1e-9)) continue;
        rs.s.push_back({t, s.r_s()});
        char l[16];
        std::snprintf(l, sizeof l, "%.2f", s.r_s());
        rs_changes.push_back({t, last_pos, l});
      } else if (tp == T::kHaptic.name) {
        cues.push_back(t);
      } else if (tp == T::kGesture.name) {
        bilateral_msgs::msg::Gesture g;
        if (decode(m.data, g) && g.gesture() != GC::REST) gestures.push_back({t, last_pos, gesture_name(g.gesture())});
      } else if (tp == T::kWarning.name) {
        bilateral_msgs::msg::Warning w;
        if (!decode(m.data, w) || !w.active()) continue;
        const core::Vec2 at(w.position().x(), w.position().y());
        if (w.code() == WC::TARGET_REACHED) reached.push_back({t, at, "reached"});
        if (w.code() == WC::HELP_REQUESTED_BLOCKED) help.push_back({t, at, "help"});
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
    auto r_s_at = [&](double t) {
      double v = rs.s.empty() ? sc.r_o : rs.s.front().v;
      for (const auto& s : rs.s) {
        if (s.t <= t) v = s.v;
      }
      return v;
    };

    // ---- Fig. 11: the room in metres
    const auto& b = sc.map.bounds();
    const bp::Ticks xt = bp::nice_ticks(b.min.x(), b.max.x(), 6), yt = bp::nice_ticks(b.min.y(), b.max.y(), 6);
    const int left = 70, top = 40, legend_w = 260, bottom = 70;
    const double scale = 640.0 / std::max(xt.hi - xt.lo, yt.hi - yt.lo);
    const int pw = static_cast<int>((xt.hi - xt.lo) * scale), ph = static_cast<int>((yt.hi - yt.lo) * scale);
    cv::Mat fig(top + ph + bottom, left + pw + legend_w, CV_8UC3, kWhite);
    auto px = [&](const core::Vec2& q) {
      return cv::Point(left + static_cast<int>((q.x() - xt.lo) * scale),
                       top + ph - static_cast<int>((q.y() - yt.lo) * scale));
    };
    for (double v : xt.values) {
      cv::line(fig, px({v, yt.lo}), px({v, yt.hi}), kGrey, 1);
      text(fig, xt.label(v), px({v, yt.lo}) + cv::Point(-text_width(xt.label(v)) / 2, 18));
    }
    for (double v : yt.values) {
      cv::line(fig, px({xt.lo, v}), px({xt.hi, v}), kGrey, 1);
      text(fig, yt.label(v), px({xt.lo, v}) + cv::Point(-10 - text_width(yt.label(v)), 5));
    }
    text(fig, "x [m]", cv::Point(left + pw / 2 - 20, top + ph + 40), 0.5);
    text(fig, "y [m]", cv::Point(8, top - 14), 0.5);
    // The r_s band along the flown trajectory (every 0.25 s), translucent.
    cv::Mat band = fig.clone();
    double next_band = 0;
    for (const auto& [t, q] : traj) {
      if (t < next_band) continue;
      next_band = t + 0.25;
      cv::circle(band, px(q), static_cast<int>(r_s_at(t) * scale), cv::Scalar(200, 200, 255), cv::FILLED, cv::LINE_AA);
    }
    cv::addWeighted(band, 0.45, fig, 0.55, 0, fig);
    for (const auto& s : sc.map.segments()) cv::line(fig, px(s.a), px(s.b), kBlack, 3, cv::LINE_AA);
    for (std::size_t k = 1; k < path.size(); ++k) dashed(fig, px(path[k - 1]), px(path[k]), kGreen, 2, 6, 5);
    std::size_t closest = 0;
    for (std::size_t k = 0; k < traj.size(); ++k) {
      if (sc.map.d_obs(traj[k].second) < sc.map.d_obs(traj[closest].second)) closest = k;
      if (k == 0) continue;
      cv::line(fig, px(traj[k - 1].second), px(traj[k].second), time_colour(traj[k].first / std::max(1e-9, t_end)), 3,
               cv::LINE_AA);
    }
    const core::Vec2 c = traj[closest].second;
    const double d_min = sc.map.d_obs(c);
    cv::circle(fig, px(c), static_cast<int>(d_min * scale), kRed, 2, cv::LINE_AA);
    cv::circle(fig, px(c), static_cast<int>(sc.uav_radius * scale), kBlue, 2, cv::LINE_AA);
    for (const auto& e : help) {  // help requests: orange triangles where the executor asked
      const cv::Point q = px(e.where);
      std::vector<cv::Point> tri = {q + cv::Point(0, -9), q + cv::Point(-8, 6), q + cv::Point(8, 6)};
      cv::fillConvexPoly(fig, tri, kOrange, cv::LINE_AA);
    }
    for (const auto& e : rs_changes) {  // r_s changes: magenta diamonds with the new value
      const cv::Point q = px(e.where);
      std::vector<cv::Point> dia = {q + cv::Point(0, -6), q + cv::Point(6, 0), q + cv::Point(0, 6),
                                    q + cv::Point(-6, 0)};
      cv::fillConvexPoly(fig, dia, kMagenta, cv::LINE_AA);
    }
    cv::rectangle(fig, cv::Rect(left, top, pw, ph), kBlack, 1);
    // Legend and colour bar, to the right of the room.
    int lx = left + pw + 20, ly = top + 10;
    auto entry = [&](const std::string& name, auto draw) {
      draw(cv::Point(lx + 12, ly - 4));
      text(fig, name, cv::Point(lx + 30, ly));
      ly += 22;
    };
    entry("walls", [&](cv::Point q) { cv::line(fig, q + cv::Point(-10, 0), q + cv::Point(10, 0), kBlack, 3); });
    entry("path (A*)", [&](cv::Point q) { dashed(fig, q + cv::Point(-10, 0), q + cv::Point(10, 0), kGreen, 2, 5, 4); });
    entry("flown, by time",
          [&](cv::Point q) { cv::line(fig, q + cv::Point(-10, 0), q + cv::Point(10, 0), kMagenta, 3); });
    entry("r_s band", [&](cv::Point q) { cv::circle(fig, q, 7, cv::Scalar(200, 200, 255), cv::FILLED); });
    entry("help requested", [&](cv::Point q) {
      std::vector<cv::Point> tri = {q + cv::Point(0, -7), q + cv::Point(-6, 5), q + cv::Point(6, 5)};
      cv::fillConvexPoly(fig, tri, kOrange);
    });
    entry("r_s changed", [&](cv::Point q) {
      std::vector<cv::Point> dia = {q + cv::Point(0, -5), q + cv::Point(5, 0), q + cv::Point(0, 5),
                                    q + cv::Point(-5, 0)};
      cv::fillConvexPoly(fig, dia, kMagenta);
    });
    entry("closest approach", [&](cv::Point q) { cv::circle(fig, q, 7, kRed, 2); });
    entry("UAV size", [&](cv::Point q) { cv::circle(fig, q, 7, kBlue, 2); });
    ly += 6;
    text(fig, "time [s]", cv::Point(lx, ly));
    ly += 10;
    const int bar_h = 160;
    for (int k = 0; k < bar_h; ++k)
      cv::line(fig, cv::Point(lx, ly + k), cv::Point(lx + 16, ly + k), time_colour(1.0 * k / bar_h));
    const bp::Ticks ct = bp::nice_ticks(0, t_end, 4);
    for (double v : ct.values) {
      if (v > t_end + 1e-9) continue;
      const int yy = ly + static_cast<int>(v / std::max(1e-9, t_end) * bar_h);
      cv::line(fig, cv::Point(lx + 16, yy), cv::Point(lx + 20, yy), kBlack, 1);
      text(fig, ct.label(v), cv::Point(lx + 24, yy + 5));
    }
    char caption[200];
    std::snprintf(caption, sizeof caption,
                  "closest approach %.3f m (gap %.3f m), UAV radius %.2f m, %.1f s, %zu help request(s)", d_min,
                  d_min - sc.uav_radius, sc.uav_radius, t_end, help.size());
    text(fig, caption, cv::Point(left, top + ph + 62), 0.45);
    const std::string f11 = out_dir + "/fig11_trajectory.png", f12 = out_dir + "/fig12_time.png";
    if (!cv::imwrite(f11, fig)) throw std::runtime_error("cannot write " + f11);

    // ---- Fig. 12: one shared time axis
    const bp::Ticks tt = bp::nice_ticks(0, t_end, 8);
    const int l12 = 80, w12 = 820, h12 = 170, gap = 40, legend12 = 150;
    cv::Mat t12(40 + 4 * (h12 + gap) + 110, l12 + w12 + legend12, CV_8UC3, kWhite);
    std::vector<cv::Rect> rows;
    for (int k = 0; k < 4; ++k) rows.emplace_back(l12, 40 + k * (h12 + gap), w12, h12);
    panel(t12, rows[0], "x", {x, xsp}, tt, "m", false);
    panel(t12, rows[1], "y", {y, ysp}, tt, "m", false);
    panel(t12, rows[2], "d_obs(x_c) and r_s", {dobs, rs}, tt, "m", false);
    panel(t12, rows[3], "feedback signal", {fb}, tt, "on/off", false);
    const cv::Rect strip(l12, rows[3].y + h12 + 24, w12, 46);
    for (double t : tt.values) {
      const int xx = strip.x + static_cast<int>((t - tt.lo) / (tt.hi - tt.lo) * strip.width);
      cv::line(t12, cv::Point(xx, strip.y), cv::Point(xx, strip.y + strip.height), kGrey, 1);
      text(t12, tt.label(t), cv::Point(xx - text_width(tt.label(t)) / 2, strip.y + strip.height + 18));
    }
    cv::rectangle(t12, strip, kBlack, 1);
    text(t12, "events", cv::Point(strip.x, strip.y - 6), 0.5);
    text(t12, "t [s] since the target was set", cv::Point(l12 + w12 / 2 - 110, strip.y + strip.height + 40), 0.5);
    auto tx = [&](double t) { return l12 + static_cast<int>((t - tt.lo) / (tt.hi - tt.lo) * w12); };
    // Help requests and reach events through every panel; gestures in the event strip.
    for (const auto& e : help) {
      for (const auto& r : rows)
        dashed(t12, cv::Point(tx(e.t), r.y), cv::Point(tx(e.t), r.y + r.height), kOrange, 2, 5, 4);
      cv::line(t12, cv::Point(tx(e.t), strip.y + 2), cv::Point(tx(e.t), strip.y + 16), kOrange, 3);
    }
    for (const auto& e : reached) {
      for (const auto& r : rows)
        dashed(t12, cv::Point(tx(e.t), r.y), cv::Point(tx(e.t), r.y + r.height), kGreen, 2, 5, 4);
      cv::line(t12, cv::Point(tx(e.t), strip.y + 2), cv::Point(tx(e.t), strip.y + 16), kGreen, 3);
    }
    int last_label_x = -1000;
    for (const auto& e : gestures) {
      cv::line(t12, cv::Point(tx(e.t), strip.y + 20), cv::Point(tx(e.t), strip.y + 30), kBlue, 2);
      if (tx(e.t) - last_label_x > 50) {
        text(t12, e.label, cv::Point(tx(e.t) - 10, strip.y + 43), 0.35, kBlue);
        last_label_x = tx(e.t);
      }
    }
    int ey = strip.y + 10;
    for (const auto& [name, colour] : std::vector<std::pair<std::string, cv::Scalar>>{
             {"help request", kOrange}, {"target reached", kGreen}, {"gesture", kBlue}}) {
      cv::line(t12, cv::Point(l12 + w12 + 12, ey - 4), cv::Point(l12 + w12 + 32, ey - 4), colour, 3);
      text(t12, name, cv::Point(l12 + w12 + 38, ey));
      ey += 16;
    }
    if (!cv::imwrite(f12, t12)) throw std::runtime_error("cannot write " + f12);
    std::printf(
        "{\"fig11\":\"%s\",\"fig12\":\"%s\",\"states\":%zu,\"closest_approach_m\":%.3f,\"haptic_cues\":%zu,"
        "\"duration_s\":%.2f,\"reach_events\":%zu,\"first_reach_s\":%.2f,\"help_events\":%zu,"
        "\"r_s_changes\":%zu,\"gesture_events\":%zu,\"time_tick_s\":%g}\n",
        f11.c_str(), f12.c_str(), traj.size(), d_min, cues.size(), t_end, reached.size(),
        reached.empty() ? -1.0 : reached.front().t, help.size(), rs_changes.size(), gestures.size(), tt.step);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bilateral_plots: error: %s\n", e.what());
    return 2;
  }
}
