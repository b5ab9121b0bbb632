#include "bilateral_app/convert.hpp"

#include "bilateral_app/codes_check.hpp"

#include <cmath>

#include "bilateral_core/travel_weight.hpp"

namespace bilateral::app {

double mono_now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

builtin_interfaces::msg::Time stamp_now() {
  const auto ns =
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
  builtin_interfaces::msg::Time t;
  t.sec(static_cast<int32_t>(ns / 1000000000));
  t.nanosec(static_cast<uint32_t>(ns % 1000000000));
  return t;
}

double stamp_seconds(const builtin_interfaces::msg::Time& t) { return t.sec() + t.nanosec() * 1e-9; }

std_msgs::msg::Header header(const std::string& frame) {
  std_msgs::msg::Header h;
  h.stamp(stamp_now());
  h.frame_id(frame);
  return h;
}

core::UavState from_odometry(const nav_msgs::msg::Odometry& o) {
  core::UavState s;
  const auto& p = o.pose().pose().position();
  const auto& q = o.pose().pose().orientation();
  s.position = {p.x(), p.y(), p.z()};
  s.yaw = std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()), 1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
  const auto& v = o.twist().twist().linear();
  const double c = std::cos(s.yaw), sn = std::sin(s.yaw);
  s.velocity = {c * v.x() - sn * v.y(), sn * v.x() + c * v.y(), v.z()};
  s.yaw_rate = o.twist().twist().angular().z();
  return s;
}

nav_msgs::msg::Odometry to_odometry(const core::UavState& s, const builtin_interfaces::msg::Time& stamp) {
  nav_msgs::msg::Odometry o;
  o.header().stamp(stamp);
  o.header().frame_id("map");
  o.child_frame_id("base_link");
  auto& pose = o.pose().pose();
  pose.position().x(s.position.x());
  pose.position().y(s.position.y());
  pose.position().z(s.position.z());
  pose.orientation().z(std::sin(0.5 * s.yaw));
  pose.orientation().w(std::cos(0.5 * s.yaw));
  const double c = std::cos(s.yaw), sn = std::sin(s.yaw);
  auto& lin = o.twist().twist().linear();
  lin.x(c * s.velocity.x() + sn * s.velocity.y());
  lin.y(-sn * s.velocity.x() + c * s.velocity.y());
  lin.z(s.velocity.z());
  o.twist().twist().angular().z(s.yaw_rate);
  return o;
}

geometry_msgs::msg::Point point(const core::Vec2& v, double z) {
  geometry_msgs::msg::Point p;
  p.x(v.x());
  p.y(v.y());
  p.z(z);
  return p;
}

core::Vec2 vec2(const geometry_msgs::msg::Point& p) { return {p.x(), p.y()}; }

std::vector<core::Vec2> from_path(const nav_msgs::msg::Path& p) {
  std::vector<core::Vec2> out;
  out.reserve(p.poses().size());
  for (const auto& ps : p.poses()) out.push_back(vec2(ps.pose().position()));
  return out;
}

nav_msgs::msg::Path to_path(const std::vector<core::Vec2>& points, double z) {
  nav_msgs::msg::Path path;
  path.header(header());
  for (const auto& q : points) {
    geometry_msgs::msg::PoseStamped ps;
    ps.header(path.header());
    ps.pose().position(point(q, z));
    ps.pose().orientation().w(1.0);
    path.poses().push_back(ps);
  }
  return path;
}

geometry_msgs::msg::Twist to_twist(const core::TwistCommand& c) {
  geometry_msgs::msg::Twist t;
  t.linear().x(c.linear_x);
  t.linear().y(c.linear_y);
  t.linear().z(c.linear_z);
  t.angular().z(c.angular_z);
  return t;
}

core::TwistCommand from_twist(const geometry_msgs::msg::Twist& t) {
  return {t.linear().x(), t.linear().y(), t.linear().z(), t.angular().z()};
}

nav_msgs::msg::OccupancyGrid to_occupancy_grid(const core::ObstacleMap& map) {
  nav_msgs::msg::OccupancyGrid g;
  g.header(header());
  const double res = map.resolution();
  const core::Vec2 size = map.bounds().max - map.bounds().min;
  const uint32_t w = static_cast<uint32_t>(std::ceil(size.x() / res - 1e-9));
  const uint32_t h = static_cast<uint32_t>(std::ceil(size.y() / res - 1e-9));
  g.info().map_load_time(stamp_now());
  g.info().resolution(static_cast<float>(res));
  g.info().width(w);
  g.info().height(h);
  g.info().origin().position(point(map.bounds().min));
  g.info().origin().orientation().w(1.0);
  g.data().resize(static_cast<size_t>(w) * h);
  const double half_diag = res * std::sqrt(0.5);
  for (uint32_t j = 0; j < h; ++j) {
    for (uint32_t i = 0; i < w; ++i) {
      const core::Vec2 c = map.bounds().min + core::Vec2(i + 0.5, j + 0.5) * res;
      g.data()[static_cast<size_t>(j) * w + i] = map.d_obs(c) <= half_diag ? 100 : 0;
    }
  }
  return g;
}

bilateral_msgs::msg::Warning make_warning(uint8_t code, uint8_t severity, bool active, const core::Vec2& where,
                                          const std::string& source, const std::string& text) {
  bilateral_msgs::msg::Warning w;
  w.header(header());
  w.code(code);
  w.severity(severity);
  w.active(active);
  w.position(point(where));
  w.source(source);
  w.text(text);
  return w;
}

}  // namespace bilateral::app
