#include "bilateral_io/map_io.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace bilateral::io {
namespace fs = std::filesystem;
using core::Vec2;

namespace {
std::string join(const std::string& a, const std::string& b) { return a.empty() ? b : a + "." + b; }

// Binary (P5) or ASCII (P2) PGM, 8-bit.
core::Raster read_pgm(const std::string& path, const std::string& yaml_file, double resolution, Vec2 origin,
                      bool negate, double occupied_thresh) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(yaml_file, "image", "cannot open image '" + path + "'");
  auto token = [&]() {
    std::string t;
    while (in >> t) {
      if (t[0] == '#') {
        std::string rest;
        std::getline(in, rest);
        continue;
      }
      return t;
    }
    throw ConfigError(yaml_file, "image", "'" + path + "' is truncated");
  };
  const std::string magic = token();
  if (magic != "P5" && magic != "P2")
    throw ConfigError(yaml_file, "image", "'" + path + "' is not a PGM (P5/P2) image");
  const int w = std::stoi(token()), h = std::stoi(token()), maxv = std::stoi(token());
  if (w <= 0 || h <= 0 || maxv <= 0 || maxv > 255)
    throw ConfigError(yaml_file, "image", "'" + path + "': unsupported size or depth");
  core::Raster r;
  r.width = w;
  r.height = h;
  r.resolution = resolution;
  r.origin = origin;
  r.occupied.assign(static_cast<size_t>(w) * h, 0);
  if (magic == "P5") in.get();
  for (int row = 0; row < h; ++row) {
    for (int col = 0; col < w; ++col) {
      int v;
      if (magic == "P5") {
        const int c = in.get();
        if (c == EOF) throw ConfigError(yaml_file, "image", "'" + path + "' is truncated");
        v = c;
      } else {
        v = std::stoi(token());
      }
      // map_server "trinary": p = (max - v) / max is the occupancy probability (negate flips it).
      double p = static_cast<double>(maxv - v) / maxv;
      if (negate) p = 1.0 - p;
      // Image row 0 is the top of the map; raster row 0 is the bottom (y up).
      r.occupied[static_cast<size_t>(h - 1 - row) * w + col] = p > occupied_thresh ? 1 : 0;
    }
  }
  return r;
}
}  // namespace

core::ObstacleMap map_from_yaml(const YamlDoc& doc, const std::string& key) {
  if (doc.has(join(key, "image"))) {
    doc.reject_unknown(key, {"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh", "mode"});
    const double res = doc.require_double(join(key, "resolution"));
    if (!(res > 0)) doc.fail(join(key, "resolution"), "must be positive");
    const Vec2 origin = doc.require_vec2(join(key, "origin"));
    const std::string image = doc.get_string(join(key, "image"), "");
    fs::path img(image);
    if (img.is_relative()) img = fs::path(doc.file()).parent_path() / img;
    const double occ = doc.get_double(join(key, "occupied_thresh"), 0.65);
    if (occ <= 0 || occ >= 1) doc.fail(join(key, "occupied_thresh"), "must be in (0, 1)");
    return core::ObstacleMap::from_raster(
        read_pgm(img.string(), doc.file(), res, origin, doc.get_int(join(key, "negate"), 0) != 0, occ));
  }
  doc.reject_unknown(key, {"bounds", "resolution", "obstacles", "bounds_are_walls", "max_nodes", "max_obstacles"});
  core::Bounds b;
  b.min = doc.require_vec2(join(key, "bounds.min"));
  b.max = doc.require_vec2(join(key, "bounds.max"));
  if (!(b.max.x() > b.min.x() && b.max.y() > b.min.y()))
    doc.fail(join(key, "bounds"), "max must exceed min in x and y");
  const double res = doc.get_double(join(key, "resolution"), 0.05);
  if (!(res > 0 && res <= 1.0)) doc.fail(join(key, "resolution"), "must be in (0, 1] metres");
  // Every component builds grids of this map (distance field, travel weights, search): their
  // size is known now, so a map too large is refused here, with the numbers, before anything
  // starts (computed in double: a 10 km map at 1 cm overflows any int).
  const double max_nodes = doc.get_double(join(key, "max_nodes"), kDefaultMaxMapNodes);
  if (!(max_nodes >= 1)) doc.fail(join(key, "max_nodes"), "must be at least 1");
  const double nx = std::floor((b.max.x() - b.min.x()) / res) + 1, ny = std::floor((b.max.y() - b.min.y()) / res) + 1;
  if (!(nx * ny <= max_nodes)) {
    char why[320];
    std::snprintf(why, sizeof why,
                  "%.6g x %.6g m at %.4g m is %.0f x %.0f = %.3g grid nodes (about %.3g GB per grid at %d bytes "
                  "a node); the limit is %.0f nodes (%s): coarsen the resolution or shrink the bounds",
                  b.max.x() - b.min.x(), b.max.y() - b.min.y(), res, nx, ny, nx * ny, nx * ny * kBytesPerMapNode / 1e9,
                  kBytesPerMapNode, max_nodes, join(key, "max_nodes").c_str());
    doc.fail(join(key, "resolution"), why);
  }
  std::vector<core::Segment> segs;
  const YAML::Node obs = doc.at(join(key, "obstacles"));
  if (obs) {
    if (!obs.IsSequence()) doc.fail(join(key, "obstacles"), "expected a list of segments [[x1, y1], [x2, y2]]");
    // The distance field is computed per obstacle over the grid: their count is bounded too.
    const double max_obstacles = doc.get_double(join(key, "max_obstacles"), kDefaultMaxObstacles);
    if (static_cast<double>(obs.size()) > max_obstacles) {
      doc.fail(join(key, "obstacles"), std::to_string(obs.size()) + " segments; the limit is " +
                                           std::to_string(static_cast<long long>(max_obstacles)) + " (" +
                                           join(key, "max_obstacles") +
                                           "): the distance field costs one pass over the grid per segment");
    }
    for (std::size_t k = 0; k < obs.size(); ++k) {
      const std::string ok = join(key, "obstacles") + "[" + std::to_string(k) + "]";
      if (!obs[k].IsSequence() || obs[k].size() != 2) doc.fail(ok, "expected a segment [[x1, y1], [x2, y2]]");
      segs.push_back({doc.vec2(obs[k][0], ok), doc.vec2(obs[k][1], ok)});
    }
  }
  return core::ObstacleMap::from_segments(std::move(segs), b, res, doc.get_bool(join(key, "bounds_are_walls"), true));
}

core::ObstacleMap load_map(const std::string& path) {
  const YamlDoc doc = YamlDoc::load(path);
  return map_from_yaml(doc, doc.has("map") ? "map" : "");
}

core::ObstacleMap load_movingai_map(const std::string& path, double resolution) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path, "", "cannot open file");
  std::string line, word;
  int w = -1, h = -1;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();  // CRLF files (Berlin)
    std::istringstream ls(line);
    ls >> word;
    if (word == "type") continue;
    if (word == "height")
      ls >> h;
    else if (word == "width")
      ls >> w;
    else if (word == "map")
      break;
    else
      throw ConfigError(path, word, "unexpected header line");
  }
  if (w <= 0 || h <= 0) throw ConfigError(path, "width/height", "missing or not positive");
  core::Raster r;
  r.width = w;
  r.height = h;
  r.resolution = resolution;
  r.occupied.assign(static_cast<size_t>(w) * h, 1);
  for (int y = 0; y < h; ++y) {
    if (!std::getline(in, line))
      throw ConfigError(path, "map", "only " + std::to_string(y) + " of " + std::to_string(h) + " rows");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (static_cast<int>(line.size()) < w)
      throw ConfigError(path, "map", "row " + std::to_string(y) + " is shorter than the width");
    for (int x = 0; x < w; ++x) {
      const char c = line[x];
      const bool passable = c == '.' || c == 'G' || c == 'S';
      r.occupied[static_cast<size_t>(h - 1 - y) * w + x] = passable ? 0 : 1;
    }
  }
  return core::ObstacleMap::from_raster(std::move(r));
}

std::vector<MovingAiScenario> load_movingai_scenarios(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path, "", "cannot open file");
  std::vector<MovingAiScenario> out;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line.rfind("version", 0) == 0) continue;
    std::istringstream ls(line);
    MovingAiScenario s;
    std::string len;
    if (!(ls >> s.bucket >> s.map >> s.width >> s.height >> s.start_x >> s.start_y >> s.goal_x >> s.goal_y >> len)) {
      throw ConfigError(path, "line " + std::to_string(lineno), "expected 9 tab-separated fields");
    }
    s.optimal_length = std::stod(len);
    const auto dot = len.find('.');
    s.decimals = dot == std::string::npos ? 0 : static_cast<int>(len.size() - dot - 1);
    out.push_back(s);
  }
  return out;
}

double movingai_tolerance(const MovingAiScenario& s) {
  return s.decimals >= 8 ? 1e-6 : std::max(1e-9, 5e-6 * s.optimal_length);
}

}  // namespace bilateral::io
