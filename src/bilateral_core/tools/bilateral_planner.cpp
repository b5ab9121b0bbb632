// bilateral_planner: plan on any supported map between two points, or run a Moving AI .scen
// file; ends with one JSON line {"scenarios":N,"matched":M,"mean_us":T,"expansions":E}.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

#include "bilateral_core/astar.hpp"
#include "bilateral_io/map_io.hpp"

namespace core = bilateral::core;
namespace io = bilateral::io;
using Clock = std::chrono::steady_clock;

namespace {
const char* kUsage =
    "usage: bilateral_planner --map FILE [--from X,Y --to X,Y] [--scen FILE] [options]\n"
    "\n"
    "Plans with the project's A* (eq. (1)-(2) of the paper) on a segment map (YAML), a ROS\n"
    "map_server map (YAML + PGM) or a Moving AI .map; with --scen, runs every query of a Moving\n"
    "AI scenario file with uniform weights and checks each length against the optimal one.\n"
    "Ends with one JSON line: {\"scenarios\":N,\"matched\":M,\"mean_us\":T,\"expansions\":E}.\n"
    "\n"
    "options:\n"
    "  --map FILE        map file (.yaml or .map)\n"
    "  --from X,Y        start in map coordinates (metres; Moving AI: cell x,y as in the file)\n"
    "  --to X,Y          target\n"
    "  --scen FILE       Moving AI scenario file (uses --map, or the map next to the .scen)\n"
    "  --mode MODE       r_s handling, Fig. 7: aware (default), influenced, ignoring\n"
    "  --r-s R           safety distance for --mode influenced (default r_o)\n"
    "  --r-i R --r-o R   limits of r_s (default %g, %g)\n"
    "  --hard-clearance C  nodes closer than C to an obstacle are not traversable, so a gap narrower\n"
    "                    than 2 C gets no path, as in the system (default: r_i on segment and map_server\n"
    "                    maps; 0 on Moving AI maps, the benchmark's point robot)\n"
    "  --alpha A         eq. (2) scale factor (default %g)\n"
    "  --beta B          eq. (2) offset (default %g)\n"
    "  --chi C           admissibility factor (default %g; 1 for --scen)\n"
    "  --uniform         uniform weights (w = 1)\n"
    "  --corner-cutting  allow diagonal steps past blocked cells (the thesis's worked example)\n"
    "  --landmarks N     differential heuristic from N landmarks (0-64, default 0): one Dijkstra\n"
    "                    each before the first query, 4 bytes per node each; fewer expansions on\n"
    "                    rooms, mazes and random obstacles (docs/performance.md)\n"
    "  --quiet           no per-query lines\n"
    "  -h, --help        this help\n";

bool parse_xy(const char* s, core::Vec2& out) {
  double x, y;
  char extra;
  if (std::sscanf(s, "%lf,%lf%c", &x, &y, &extra) != 2 || !std::isfinite(x) || !std::isfinite(y)) return false;
  out = core::Vec2(x, y);
  return true;
}
[[noreturn]] void usage_error(const std::string& msg) {
  std::fprintf(stderr, "bilateral_planner: error: %s\n(see bilateral_planner --help)\n", msg.c_str());
  std::exit(2);
}
bool ends_with(const std::string& s, const std::string& suf) {
  return s.size() >= suf.size() && s.compare(s.size() - suf.size(), suf.size(), suf) == 0;
}
}  // namespace

int main(int argc, char** argv) {
  std::string map_file, scen_file, mode = "aware";
  core::Vec2 from, to;
  bool have_from = false, have_to = false, uniform = false, quiet = false;
  core::TravelWeightParams twp;
  core::AStarOptions opt;
  bool chi_given = false;
  int landmarks = 0;
  double r_s = -1;             // -1: r_o
  double hard_clearance = -1;  // -1: the default for the map's kind
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= argc) usage_error("option '" + a + "' needs a value");
      return argv[++i];
    };
    auto number = [&]() {
      const char* v = value();
      char* end = nullptr;
      const double d = std::strtod(v, &end);
      if (end == v || *end != '\0' || !std::isfinite(d))
        usage_error("invalid number '" + std::string(v) + "' for " + a);
      return d;
    };
    if (a == "-h" || a == "--help") {
      // The defaults are the core's declarations (param_decl.hpp), not copies.
      std::printf(kUsage, core::experiment_decl::r_i.default_value, core::experiment_decl::r_o.default_value,
                  core::weight_decl::alpha.default_value, core::weight_decl::beta.default_value,
                  core::astar_decl::chi.default_value);
      return 0;
    } else if (a == "--map")
      map_file = value();
    else if (a == "--scen")
      scen_file = value();
    else if (a == "--from") {
      if (!parse_xy(value(), from)) usage_error("--from needs X,Y");
      have_from = true;
    } else if (a == "--to") {
      if (!parse_xy(value(), to)) usage_error("--to needs X,Y");
      have_to = true;
    } else if (a == "--mode")
      mode = value();
    else if (a == "--r-s")
      r_s = number();
    else if (a == "--r-i")
      twp.r_i = number();
    else if (a == "--r-o")
      twp.r_o = number();
    else if (a == "--hard-clearance") {
      hard_clearance = number();
      if (hard_clearance < 0) usage_error("--hard-clearance must be at least 0");
    } else if (a == "--alpha")
      twp.alpha = number();
    else if (a == "--beta")
      twp.beta = number();
    else if (a == "--chi") {
      opt.chi = number();
      chi_given = true;
    } else if (a == "--uniform")
      uniform = true;
    else if (a == "--corner-cutting")
      opt.allow_corner_cutting = true;
    else if (a == "--landmarks") {
      const double n = number();
      if (n < 0 || n > 64 || n != std::floor(n)) usage_error("--landmarks must be a whole number in [0, 64]");
      landmarks = static_cast<int>(n);
    } else if (a == "--quiet")
      quiet = true;
    else
      usage_error("unknown option '" + a + "'");
  }
  try {
    if (!scen_file.empty()) {
      const auto scen = io::load_movingai_scenarios(scen_file);
      if (scen.empty()) usage_error("no scenarios in " + scen_file);
      if (map_file.empty()) {
        map_file =
            (std::filesystem::path(scen_file).parent_path() / std::filesystem::path(scen[0].map).filename()).string();
      }
      const core::ObstacleMap map = io::load_movingai_map(map_file);
      const core::WeightGrid wg(map, twp, core::RsMode::IgnoringRs, 0.0, true);
      core::AStarPlanner planner(wg);
      planner.build_landmarks(landmarks);
      if (!chi_given) opt.chi = 1.0;
      const int h = map.raster()->height;
      std::size_t matched = 0, expansions = 0;
      double total_us = 0;
      for (std::size_t k = 0; k < scen.size(); ++k) {
        const auto& s = scen[k];
        const auto t0 = Clock::now();
        const auto r =
            planner.plan(core::Cell{s.start_x, h - 1 - s.start_y}, core::Cell{s.goal_x, h - 1 - s.goal_y}, opt);
        const double us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
        total_us += us;
        expansions += r.expansions;
        const bool ok =
            r.status == core::PlanStatus::Reached && std::abs(r.cost - s.optimal_length) <= io::movingai_tolerance(s);
        matched += ok ? 1 : 0;
        if (!quiet) {
          std::printf("%zu\t(%d,%d)->(%d,%d)\tstatus=%s\tlength=%.8f\toptimal=%.8f\t%s\texpansions=%zu\tus=%.1f\n", k,
                      s.start_x, s.start_y, s.goal_x, s.goal_y, core::to_string(r.status), r.cost, s.optimal_length,
                      ok ? "match" : "MISMATCH", r.expansions, us);
        }
      }
      std::printf("{\"scenarios\":%zu,\"matched\":%zu,\"mean_us\":%.2f,\"expansions\":%zu}\n", scen.size(), matched,
                  total_us / scen.size(), expansions);
      return matched == scen.size() ? 0 : 1;
    }
    if (map_file.empty() || !have_from || !have_to) usage_error("give --map with --from and --to, or --scen");
    const bool movingai = ends_with(map_file, ".map");
    const core::ObstacleMap map = movingai ? io::load_movingai_map(map_file) : io::load_map(map_file);
    if (movingai) {
      const int h = map.raster()->height;
      // Moving AI coordinates name cells with y down: convert to cell centres, y up.
      from = core::Vec2(from.x() + 0.5, h - 1 - from.y() + 0.5);
      to = core::Vec2(to.x() + 0.5, h - 1 - to.y() + 0.5);
      uniform = true;
    }
    const core::RsMode m = core::rs_mode_from_string(mode);
    // The system's impassable-gap rule (a gap narrower than 2 hard_clearance is a wall).
    const double clearance = hard_clearance >= 0 ? hard_clearance : movingai ? 0.0 : twp.r_i;
    const core::WeightGrid wg(map, twp, m, r_s < 0 ? twp.r_o : r_s, uniform, clearance);
    core::AStarPlanner planner(wg);
    planner.build_landmarks(opt.allow_corner_cutting ? 0 : landmarks);
    const auto t0 = Clock::now();
    const auto r = planner.plan(from, to, opt);
    const double us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
    if (!quiet) {
      std::printf("status=%s cost=%.4f length_m=%.4f nodes=%zu expansions=%zu us=%.1f\n", core::to_string(r.status),
                  r.cost, r.length_m, r.points.size(), r.expansions, us);
      for (const auto& p : r.points) std::printf("%.4f %.4f\n", p.x(), p.y());
    }
    std::printf("{\"scenarios\":1,\"matched\":%d,\"mean_us\":%.2f,\"expansions\":%zu}\n",
                r.status == core::PlanStatus::Reached ? 1 : 0, us, r.expansions);
    return r.status == core::PlanStatus::StartBlocked ? 1 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bilateral_planner: error: %s\n", e.what());
    return 2;
  }
}
