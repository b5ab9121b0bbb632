// Map files: the project's segment maps (YAML), ROS map_server maps (YAML + PGM, the Nav2
// convention) and Moving AI .map files. Errors name the file, key and reason.
#pragma once
#include <string>
#include <vector>

#include "bilateral_core/obstacle_map.hpp"
#include "bilateral_io/yaml_access.hpp"

namespace bilateral::io {

/// A YAML map file: segment map (keys bounds, resolution, obstacles, bounds_are_walls) or a
/// map_server map (key image). The map may also sit under a top-level "map:" key.
core::ObstacleMap load_map(const std::string& path);
/// The segment or map_server map described by node `key` of doc ("" = the root).
/// A segment map's limits, refused at load with the numbers (keys map.max_nodes and
/// map.max_obstacles override them): 4 million grid nodes (2000 x 2000: 20 x 20 m at 1 cm, the
/// finest the planner serves in milliseconds) and 10000 segments (the distance field costs one
/// pass over the grid per segment).
inline constexpr double kDefaultMaxMapNodes = 4e6;
inline constexpr double kDefaultMaxObstacles = 10000;
inline constexpr int kBytesPerMapNode = 48;  // distance, weight, search state: the estimate in the refusal
core::ObstacleMap map_from_yaml(const YamlDoc& doc, const std::string& key);
/// Moving AI .map ("type octile"; '.', 'G', 'S' passable), one cell = resolution metres.
/// Row 0 of the file is the top: cell (x, y) of the file is raster (x, height - 1 - y).
core::ObstacleMap load_movingai_map(const std::string& path, double resolution = 1.0);

struct MovingAiScenario {
  int bucket;
  std::string map;
  int width, height;
  int start_x, start_y, goal_x, goal_y;  // file coordinates (y down)
  double optimal_length;
  int decimals;  // digits after the point in the file, for its tolerance
};
std::vector<MovingAiScenario> load_movingai_scenarios(const std::string& path);
/// The data's tolerance (src/bilateral_core/test/data/movingai/README.md): 1e-6 for 8-decimal files,
/// 5e-6 x length for the 6-significant-digit ones.
double movingai_tolerance(const MovingAiScenario& s);

}  // namespace bilateral::io
