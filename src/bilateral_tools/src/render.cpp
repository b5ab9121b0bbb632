#include "bilateral_gui/render.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <opencv2/imgproc.hpp>

namespace bilateral::gui {

View::View(const core::Bounds& b, int width_px, int status_px) : b_(b), w_(width_px), status_px_(status_px) {
  const core::Vec2 ext = b.max - b.min;
  scale_ = (w_ - 2.0 * margin_) / ext.x();
  h_ = static_cast<int>(std::lround(ext.y() * scale_)) + 2 * margin_ + status_px_;
}

cv::Point View::px(const core::Vec2& q) const {
  return {margin_ + static_cast<int>(std::lround((q.x() - b_.min.x()) * scale_)),
          h_ - status_px_ - margin_ - static_cast<int>(std::lround((q.y() - b_.min.y()) * scale_))};
}

core::Vec2 View::world(int x, int y) const {
  return {b_.min.x() + (x - margin_) / scale_, b_.min.y() + (h_ - status_px_ - margin_ - y) / scale_};
}

cv::Mat render_background(const core::ObstacleMap& map, const core::WeightGrid& weights, const View& view) {
  cv::Mat img(view.size(), CV_8UC3, cv::Scalar(255, 255, 255));
  const core::Grid& g = weights.grid();
  const int cell = std::max(1, static_cast<int>(std::ceil(g.resolution * view.scale())));
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const float w = weights.w(g.index(i, j));
      if (w <= 1.0f) continue;
      // w in (1, 100]: from light to dark blue.
      const int k = static_cast<int>(60 + 150 * (w - 1.0) / 99.0);
      const cv::Point c = view.px(g.point(i, j));
      cv::rectangle(img, cv::Rect(c.x - cell / 2, c.y - cell / 2, cell, cell), cv::Scalar(255, 255 - k, 255 - k),
                    cv::FILLED);
    }
  }
  for (const auto& s : map.segments()) cv::line(img, view.px(s.a), view.px(s.b), kObstacleBlack, 3, cv::LINE_AA);
  return img;
}

namespace {
void cross(cv::Mat& img, const cv::Point& p, const cv::Scalar& c, int r = 8) {
  cv::line(img, p + cv::Point(-r, -r), p + cv::Point(r, r), c, 2, cv::LINE_AA);
  cv::line(img, p + cv::Point(-r, r), p + cv::Point(r, -r), c, 2, cv::LINE_AA);
}

// The state's elements on img (everything but the status line).
void draw_state(cv::Mat& img, const View& view, const GuiState& s) {
  for (std::size_t k = 1; k < s.path.size(); ++k) {
    cv::line(img, view.px(s.path[k - 1]), view.px(s.path[k]), kPathGreen, 2, cv::LINE_AA);
  }
  if (!s.path.empty()) cross(img, view.px(s.path.back()), kPathGreen);  // x_t
  if (s.target) cross(img, view.px(*s.target), kTargetMagenta, 6);      // the operator's target
  if (s.x_c) {
    const cv::Point c = view.px(*s.x_c);
    if (s.r_s > 0) cv::circle(img, c, static_cast<int>(std::lround(s.r_s * view.scale())), kRsRed, 2, cv::LINE_AA);
    cv::circle(img, c, 4, kLabelGrey, cv::FILLED, cv::LINE_AA);
    if (s.velocity) {
      const cv::Point e = view.px(*s.x_c + *s.velocity);  // 1 s ahead
      cv::line(img, c, e, kVelocityYellow, 3, cv::LINE_AA);
      cv::circle(img, e, 3, kXpRed, cv::FILLED, cv::LINE_AA);
    }
  }
  if (s.x_p) cross(img, view.px(*s.x_p), kXpRed);
  if (s.x_sp) cross(img, view.px(*s.x_sp), kXspOrange, 6);
}

std::string status_text(const GuiState& s) {
  char line[256];
  std::snprintf(line, sizeof line, "r_s %.3f m (level %d/%d)%s%s  %s", s.r_s, s.level, s.levels,
                s.blocked ? "  BLOCKED: help requested" : "", s.hover ? "  HOVER" : "", s.status.c_str());
  return line;
}

constexpr int kStatusLinePx = 26;

// Status line k (0 = the top one of the status area, which is `lines` lines high).
void draw_status(cv::Mat& img, const View& view, const std::string& text, int k, int lines) {
  const int top = view.size().height - lines * kStatusLinePx - 2;
  const int y = top + k * kStatusLinePx;
  cv::rectangle(img, cv::Rect(0, y, view.size().width, kStatusLinePx), cv::Scalar(235, 235, 235), cv::FILLED);
  cv::putText(img, text, cv::Point(8, y + 18), cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
}
}  // namespace

cv::Mat render_frame(const cv::Mat& background, const View& view, const GuiState& s) {
  cv::Mat img = background.clone();
  draw_state(img, view, s);
  draw_status(img, view, status_text(s), 0, 1);
  return img;
}

int fleet_status_px(std::size_t uavs) { return static_cast<int>(std::max<std::size_t>(uavs, 1)) * kStatusLinePx + 2; }

cv::Mat render_fleet_frame(const cv::Mat& background, const View& view, const std::vector<FleetMember>& uavs,
                           std::size_t selected) {
  cv::Mat img = background.clone();
  const int lines = static_cast<int>(uavs.size());
  for (std::size_t pass = 0; pass < 2; ++pass) {  // the others first, the selected one on top
    for (std::size_t k = 0; k < uavs.size(); ++k) {
      if ((k == selected) != (pass == 1)) continue;
      const GuiState& s = uavs[k].state;
      draw_state(img, view, s);
      if (!s.x_c) continue;
      // Stacked by index, so that UAVs at one place (separate copies of one room) stay readable.
      const cv::Point at = view.px(*s.x_c) + cv::Point(8, -8 - 16 * static_cast<int>(k));
      const cv::Scalar c = s.blocked ? kHelpRed : kLabelGrey;
      cv::putText(img, uavs[k].name + (s.blocked ? " HELP" : ""), at, cv::FONT_HERSHEY_SIMPLEX, 0.5, c,
                  k == selected ? 2 : 1, cv::LINE_AA);
    }
  }
  for (std::size_t k = 0; k < uavs.size(); ++k) {
    draw_status(img, view, (k == selected ? "> " : "  ") + uavs[k].name + "  " + status_text(uavs[k].state),
                static_cast<int>(k), lines);
  }
  return img;
}

}  // namespace bilateral::gui
