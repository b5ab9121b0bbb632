// The operator GUI's picture (thesis Fig. 9 / section 3.3.3) as a pure function of the state,
// so it can be tested pixel by pixel without a window: the map with the travel weight as blue
// shading, obstacles black, the path green with a green cross at x_t, the operator's target
// magenta, x_p a red cross, x_sp an orange cross, r_s a red circle around x_c, the velocity a
// yellow line with a red dot, and a status line. For a fleet, every UAV's elements in one map,
// each x_c labelled with its name, and a status line per UAV.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "bilateral_core/obstacle_map.hpp"
#include "bilateral_core/travel_weight.hpp"

namespace bilateral::gui {

struct GuiState {
  std::optional<core::Vec2> x_c, velocity, x_p, x_sp, target;
  std::vector<core::Vec2> path;
  double r_s = 0;
  int level = -1, levels = 0;
  bool blocked = false, hover = false;
  std::string status;  // latest warning text
};

// Colours (BGR).
inline const cv::Scalar kPathGreen(0, 160, 0), kTargetMagenta(255, 0, 255), kXpRed(0, 0, 255), kXspOrange(0, 140, 255),
    kRsRed(0, 0, 200), kVelocityYellow(0, 220, 255), kObstacleBlack(0, 0, 0), kLabelGrey(60, 60, 60),
    kHelpRed(0, 0, 230);

/// World <-> pixel mapping of a map drawn into a width x height image (y up, metres).
class View {
 public:
  View(const core::Bounds& b, int width_px, int status_px = 28);
  cv::Point px(const core::Vec2& q) const;
  core::Vec2 world(int x, int y) const;
  double scale() const { return scale_; }
  cv::Size size() const { return {w_, h_}; }

 private:
  core::Bounds b_;
  int w_, h_, status_px_, margin_ = 20;
  double scale_;
};

/// The static background: travel weight shading (darker blue = higher w(x)) and obstacles.
cv::Mat render_background(const core::ObstacleMap& map, const core::WeightGrid& weights, const View& view);
/// One frame: background + the state.
cv::Mat render_frame(const cv::Mat& background, const View& view, const GuiState& s);

/// One UAV of a fleet: its name (its namespace without the slash) and what arrived from it.
struct FleetMember {
  std::string name;
  GuiState state;
};
/// The height of the status area for this many UAVs (one line each): View's status_px.
int fleet_status_px(std::size_t uavs);
/// One frame of a fleet: every UAV's elements as render_frame draws them (the selected one's
/// last, on top), each x_c labelled with its name (red while it asks for help; the k-th label
/// 16 k px higher, so co-located UAVs stay readable), and one status
/// line per UAV in order, the selected one marked "> ": the view needs
/// status_px = fleet_status_px(uavs.size()).
cv::Mat render_fleet_frame(const cv::Mat& background, const View& view, const std::vector<FleetMember>& uavs,
                           std::size_t selected);

}  // namespace bilateral::gui
