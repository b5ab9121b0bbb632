// bench_planner: the planner's performance figures of docs/performance.md, with Boost Graph's
// astar_search on the identical graph and movement rule as the baseline in the same run, and on
// the uniform maps a second peer: a plain jump point search written from the paper
// (reference_jps.hpp), never part of the core.
//   bench_planner [--movingai DIR] [--queries N] [--seed N] [--case SUBSTRING]
#include <algorithm>
#include <filesystem>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/astar_search.hpp>

#include "bilateral_core/astar.hpp"
#include "bilateral_core/setpoint_selector.hpp"
#include "bilateral_io/map_io.hpp"
#include "reference_jps.hpp"

namespace core = bilateral::core;
namespace io = bilateral::io;
using Clock = std::chrono::steady_clock;

namespace {
double us_since(Clock::time_point t0) { return std::chrono::duration<double, std::micro>(Clock::now() - t0).count(); }

using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS, boost::no_property,
                                    boost::property<boost::edge_weight_t, double>>;
using Vertex = boost::graph_traits<Graph>::vertex_descriptor;

// The same graph as the planner's: 8-connected, lateral cost w(x), diagonal eq. (1), no corner cutting.
Graph build_boost_graph(const core::WeightGrid& wg) {
  const auto& g = wg.grid();
  Graph graph(static_cast<size_t>(g.nx) * g.ny);
  auto free = [&](int i, int j) { return i >= 0 && j >= 0 && i < g.nx && j < g.ny && wg.traversable(g.index(i, j)); };
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      if (!free(i, j)) continue;
      for (int dj = -1; dj <= 1; ++dj) {
        for (int di = -1; di <= 1; ++di) {
          if ((di == 0 && dj == 0) || !free(i + di, j + dj)) continue;
          const double w = wg.w(g.index(i + di, j + dj));
          double c = w;
          if (di != 0 && dj != 0) {
            if (!free(i + di, j) || !free(i, j + dj)) continue;
            const double side = 0.5 * (wg.w(g.index(i + di, j)) + wg.w(g.index(i, j + dj)));
            c = std::sqrt(w * w + side * side);
          }
          boost::add_edge(g.index(i, j), g.index(i + di, j + dj), c, graph);
        }
      }
    }
  }
  return graph;
}

struct FoundGoal {};
struct GoalVisitor : boost::default_astar_visitor {
  Vertex goal;
  explicit GoalVisitor(Vertex g) : goal(g) {}
  void examine_vertex(Vertex u, const Graph&) const {
    if (u == goal) throw FoundGoal{};
  }
};
struct Octile : boost::astar_heuristic<Graph, double> {
  int nx, gi, gj;
  Octile(int nx_, int goal) : nx(nx_), gi(goal % nx_), gj(goal / nx_) {}
  double operator()(Vertex v) const {
    const double dx = std::abs(static_cast<int>(v) % nx - gi), dy = std::abs(static_cast<int>(v) / nx - gj);
    return (std::sqrt(2.0) - 1.0) * std::min(dx, dy) + std::max(dx, dy);
  }
};

// One Boost query with preallocated maps (the fairest use of the library); returns the cost.
double boost_query(const Graph& graph, int nx, int s, int t, std::vector<double>& dist, std::vector<double>& cost,
                   std::vector<Vertex>& pred) {
  std::fill(dist.begin(), dist.end(), std::numeric_limits<double>::infinity());
  try {
    boost::astar_search(
        graph, s, Octile(nx, t),
        boost::visitor(GoalVisitor(t))
            .distance_map(boost::make_iterator_property_map(dist.begin(), boost::get(boost::vertex_index, graph)))
            .rank_map(boost::make_iterator_property_map(cost.begin(), boost::get(boost::vertex_index, graph)))
            .predecessor_map(boost::make_iterator_property_map(pred.begin(), boost::get(boost::vertex_index, graph))));
  } catch (const FoundGoal&) {
  }
  return dist[t];
}

struct Compare {
  double ours_us = 0, astar_us = 0, boost_us = 0;  // ours: the planner as it plans (jump points where they apply)
  double jps_us = 0;                               // the plain JPS peer (uniform grids only)
  std::size_t ours_expansions = 0, astar_expansions = 0, jps_expansions = 0;
  int queries = 0, equal = 0, jps_equal = 0;
  bool uniform = false;
  double landmarks_ms = 0, landmarks_mb = 0;  // the differential heuristic's preprocessing
};

bool is_uniform(const core::WeightGrid& wg) {
  const auto& w = wg.weights();
  return std::all_of(w.begin(), w.end(), [](float x) { return x == 1.0f; });
}

// The landmarks of the planner's differential heuristic on the benchmark maps (build_landmarks).
constexpr int kLandmarks = 16;

// Each method runs the whole query set as one batch (as the Grid-Based Path Planning Competition
// runs its entries), each batch in the same run: caches hold one method's data at a time, not
// four methods' interleaved. Costs are compared query by query afterwards.
Compare compare(const core::WeightGrid& wg, const std::vector<std::pair<core::Cell, core::Cell>>& queries) {
  const Graph graph = build_boost_graph(wg);
  const int nx = wg.grid().nx;
  std::vector<double> dist(boost::num_vertices(graph)), cost(dist.size());
  std::vector<Vertex> pred(dist.size());
  core::AStarPlanner planner(wg);
  Compare c;
  const auto tl = Clock::now();
  planner.build_landmarks(kLandmarks);
  c.landmarks_ms = us_since(tl) / 1e3;
  c.landmarks_mb = 4.0 * kLandmarks * (nx + 2.0) * (wg.grid().ny + 2.0) / 1e6;
  core::AStarOptions opt;
  opt.chi = 1.0;  // the same (exact, admissible) heuristic as the Boost run
  c.uniform = is_uniform(wg);
  std::vector<uint8_t> free(dist.size());
  for (std::size_t k = 0; k < free.size(); ++k) free[k] = wg.traversable(static_cast<int>(k)) ? 1 : 0;
  bilateral::bench::ReferenceJps jps(nx, wg.grid().ny, std::move(free));
  core::AStarOptions plain = opt;
  plain.jump_points = false;  // the same planner without jump points nor landmarks: what they buy
  plain.landmarks = false;
  const std::size_t n = queries.size();
  std::vector<core::PlanStatus> ours_status(n), astar_status(n);
  std::vector<double> ours_cost(n), astar_cost(n), boost_cost(n), jps_cost(n);
  auto t0 = Clock::now();
  for (std::size_t q = 0; q < n; ++q) {
    const auto r = planner.plan(queries[q].first, queries[q].second, opt);
    ours_status[q] = r.status;
    ours_cost[q] = r.cost;
    c.ours_expansions += r.expansions;
  }
  c.ours_us = us_since(t0);
  t0 = Clock::now();
  for (std::size_t q = 0; q < n; ++q) {
    const auto a = planner.plan(queries[q].first, queries[q].second, plain);
    astar_status[q] = a.status;
    astar_cost[q] = a.cost;
    c.astar_expansions += a.expansions;
  }
  c.astar_us = us_since(t0);
  auto index = [&](core::Cell x) { return wg.grid().index(x.i, x.j); };
  t0 = Clock::now();
  for (std::size_t q = 0; q < n; ++q)
    boost_cost[q] = boost_query(graph, nx, index(queries[q].first), index(queries[q].second), dist, cost, pred);
  c.boost_us = us_since(t0);
  if (c.uniform) {
    t0 = Clock::now();
    for (std::size_t q = 0; q < n; ++q) {
      const auto j = jps.search(index(queries[q].first), index(queries[q].second));
      jps_cost[q] = j.cost;
      c.jps_expansions += j.expansions;
    }
    c.jps_us = us_since(t0);
  }
  for (std::size_t q = 0; q < n; ++q) {
    const double b = boost_cost[q];
    auto equal_to_boost = [&](double x) { return std::abs(x - b) < 1e-6 * std::max(1.0, b); };
    ++c.queries;
    const bool same = (astar_status[q] == ours_status[q]) &&
                      std::abs(astar_cost[q] - ours_cost[q]) < 1e-6 * std::max(1.0, astar_cost[q]);
    const bool both_unreachable = ours_status[q] != core::PlanStatus::Reached && std::isinf(b);
    c.equal +=
        same && (both_unreachable || (ours_status[q] == core::PlanStatus::Reached && equal_to_boost(ours_cost[q])));
    if (c.uniform)
      c.jps_equal += (jps_cost[q] < 0 && std::isinf(b)) || (jps_cost[q] >= 0 && equal_to_boost(jps_cost[q]));
  }
  return c;
}

void print_compare(const char* name, const Compare& c) {
  std::printf(
      "%-28s queries %4d  equal costs %4d  ours %10.1f us/query (%8.0f expansions)  plain A* %10.1f us (%8.0f)  boost "
      "%10.1f us/query  speed-up %.2fx (plain A* %.2fx)\n",
      name, c.queries, c.equal, c.ours_us / c.queries, static_cast<double>(c.ours_expansions) / c.queries,
      c.astar_us / c.queries, static_cast<double>(c.astar_expansions) / c.queries, c.boost_us / c.queries,
      c.boost_us / c.ours_us, c.boost_us / c.astar_us);
  std::printf("%-28s landmarks %d built in %.1f ms (%.1f MB)\n", "", kLandmarks, c.landmarks_ms, c.landmarks_mb);
  if (c.uniform)
    std::printf("%-28s plain JPS peer %10.1f us/query (%8.0f expansions)  equal costs %4d  ours / JPS %.2fx\n", "",
                c.jps_us / c.queries, static_cast<double>(c.jps_expansions) / c.queries, c.jps_equal,
                c.jps_us / c.ours_us);
}
}  // namespace

int run(int argc, char** argv) {
  std::string movingai = BILATERAL_MOVINGAI_DIR;
  int queries = 100, seed = 1;
  std::string only;  // run the cases whose name contains this (profiling one case)
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--movingai" || a == "--queries" || a == "--seed" || a == "--case") && i + 1 < argc) {
      const std::string v = argv[++i];
      if (a == "--movingai")
        movingai = v;
      else if (a == "--case")
        only = v;
      else if (a == "--queries")
        queries = std::stoi(v);
      else
        seed = std::stoi(v);
    } else {
      std::printf(
          "usage: bench_planner [--movingai DIR] [--queries N] [--seed N] [--case SUBSTRING]\n\n"
          "Planner benchmarks of docs/performance.md; Boost Graph astar_search as the baseline and, on\n"
          "uniform maps, a plain jump point search from the paper as a second peer (costs compared).\n"
          "--case runs only the cases whose name contains SUBSTRING (fig4, random, movingai_den312d,\n"
          "door_room, replan, ...).\n");
      return a == "-h" || a == "--help" ? 0 : 2;
    }
  }
  if (!std::filesystem::is_directory(movingai)) {
    std::fprintf(stderr, "bench_planner: the Moving AI maps directory '%s' does not exist (give --movingai DIR)\n",
                 movingai.c_str());
    return 2;
  }
  auto want = [&](const std::string& name) { return only.empty() || name.find(only) != std::string::npos; };
  // 1. Fig. 4 right: 51 x 51 grid, unreachable target, the whole reachable grid explored.
  if (want("fig4_worst_case_51x51")) {
    const auto m = core::ObstacleMap::from_segments(
        {{{3.5, 3.5}, {4.5, 3.5}}, {{4.5, 3.5}, {4.5, 4.5}}, {{4.5, 4.5}, {3.5, 4.5}}, {{3.5, 4.5}, {3.5, 3.5}}},
        core::Bounds{{0, 0}, {5, 5}}, 0.1, true);
    const core::WeightGrid wg(m, core::TravelWeightParams{}, core::RsMode::AwareOfLimits);
    core::AStarPlanner p(wg);
    std::vector<double> times;
    std::size_t exp = 0;
    for (int k = 0; k < 2000; ++k) {
      const auto t0 = Clock::now();
      const auto r = p.plan(core::Vec2(0.5, 0.5), core::Vec2(4.0, 4.0));
      times.push_back(us_since(t0));
      exp = r.expansions;
    }
    std::sort(times.begin(), times.end());
    // The thesis's own behaviour for comparison: no component shortcut (corner cutting on, as in
    // its worked example), so the whole reachable grid is explored before x_{h,min} is known.
    {
      core::AStarOptions cut;
      cut.allow_corner_cutting = true;
      std::vector<double> tx;
      std::size_t ex = 0;
      for (int k = 0; k < 2000; ++k) {
        const auto t0 = Clock::now();
        const auto r = p.plan(core::Vec2(0.5, 0.5), core::Vec2(4.0, 4.0), cut);
        tx.push_back(us_since(t0));
        ex = r.expansions;
      }
      std::sort(tx.begin(), tx.end());
      std::printf(
          "fig4_exhaustive_51x51        expansions %zu  p50 %.1f us  p99 %.1f us  (the whole reachable grid, as the "
          "thesis)\n",
          ex, tx[tx.size() / 2], tx[tx.size() * 99 / 100]);
    }
    // A reference for the noise of a shared host: Boost, same run, on the same redefined
    // query (start -> x_{h,min}, which it is given; it would otherwise exhaust the grid).
    const auto r = p.plan(core::Vec2(0.5, 0.5), core::Vec2(4.0, 4.0));
    const Graph graph = build_boost_graph(wg);
    std::vector<double> dist(boost::num_vertices(graph)), cost(dist.size());
    std::vector<Vertex> pred(dist.size());
    const int nx = wg.grid().nx;
    const int s = wg.grid().index(r.cells.front().i, r.cells.front().j), t = wg.grid().index(r.target.i, r.target.j);
    std::vector<double> btimes;
    double bcost = 0;
    for (int k = 0; k < 500; ++k) {
      const auto t0 = Clock::now();
      bcost = boost_query(graph, nx, s, t, dist, cost, pred);
      btimes.push_back(us_since(t0));
    }
    std::sort(btimes.begin(), btimes.end());
    std::printf(
        "fig4_worst_case_51x51        expansions %zu  p50 %.1f us  p99 %.1f us  (thesis: 0.53 s)  "
        "boost to x_h,min p50 %.1f us (cost %s)  speed-up %.2fx\n",
        exp, times[times.size() / 2], times[times.size() * 99 / 100], btimes[btimes.size() / 2],
        std::abs(bcost - r.cost) < 1e-6 * r.cost ? "equal" : "DIFFERENT",
        btimes[btimes.size() / 2] / times[times.size() / 2]);
  }
  // 2. 1000 x 1000, 20 % random obstacles, uniform weights, random queries.
  if (want("random_1000x1000_20pct")) {
    std::mt19937_64 rng(seed);
    core::Grid g;
    g.nx = g.ny = 1000;
    g.resolution = 1.0;
    std::vector<uint8_t> free(1000000);
    std::bernoulli_distribution obstacle(0.2);
    for (auto& f : free) f = obstacle(rng) ? 0 : 1;
    const core::WeightGrid wg(g, free);
    std::uniform_int_distribution<int> u(0, 999);
    std::vector<std::pair<core::Cell, core::Cell>> q;
    while (static_cast<int>(q.size()) < queries) {
      const core::Cell s{u(rng), u(rng)}, t{u(rng), u(rng)};
      if (free[s.j * 1000 + s.i] && free[t.j * 1000 + t.i]) q.push_back({s, t});
    }
    print_compare("random_1000x1000_20pct", compare(wg, q));
  }
  // 3. The Moving AI maps with their scenarios.
  for (const char* name : {"arena", "den312d", "Berlin_0_256", "maze-32-32-2", "room-32-32-4", "random-32-32-10"}) {
    if (!want("movingai_" + std::string(name))) continue;
    const std::string base = movingai + "/" + name;
    const std::string scen =
        std::string(name).find("32-32") != std::string::npos ? base + "-random-1.scen" : base + ".map.scen";
    const auto map = io::load_movingai_map(base + ".map");
    const core::WeightGrid wg(map, core::TravelWeightParams{}, core::RsMode::IgnoringRs, 0.0, true);
    std::vector<std::pair<core::Cell, core::Cell>> q;
    const int h = map.raster()->height;
    for (const auto& s : io::load_movingai_scenarios(scen))
      q.push_back({{s.start_x, h - 1 - s.start_y}, {s.goal_x, h - 1 - s.goal_y}});
    print_compare(("movingai_" + std::string(name)).c_str(), compare(wg, q));
  }
  // 4. The door room at 5 cm and 1 cm: plan time and setpoint selection per tick.
  for (double res : {0.05, 0.01}) {
    if (!want(res == 0.05 ? "door_room_5cm" : "door_room_1cm")) continue;
    const auto m = core::ObstacleMap::from_segments({{{0, 3}, {2.15, 3}}, {{2.85, 3}, {5, 3}}},
                                                    core::Bounds{{0, 0}, {5, 6}}, res, true);
    // From the map to the first path (what a new map costs: the weight grid, the planner's
    // set-up and its first, cold plan), then the plan again (warm) for its p50.
    const auto tb = Clock::now();
    const core::WeightGrid wg(m, core::TravelWeightParams{}, core::RsMode::AwareOfLimits);
    const double build_ms = us_since(tb) / 1e3;
    const auto tp = Clock::now();
    core::AStarPlanner p(wg);
    const double setup_ms = us_since(tp) / 1e3;
    const auto tf = Clock::now();
    core::PlanResult r = p.plan(core::Vec2(1.0, 1.0), core::Vec2(4.0, 5.0));
    const double first_ms = us_since(tf) / 1e3;
    std::vector<double> times;
    for (int k = 0; k < 20; ++k) {
      const auto t0 = Clock::now();
      r = p.plan(core::Vec2(1.0, 1.0), core::Vec2(4.0, 5.0));
      times.push_back(us_since(t0));
    }
    std::sort(times.begin(), times.end());
    // Boost on the same weighted graph and query (eq. (1) costs, octile heuristic): the peer on
    // the thesis's own kind of map, and the cost checked by a search nobody here wrote.
    const Graph graph = build_boost_graph(wg);
    std::vector<double> dist(boost::num_vertices(graph)), cost(dist.size());
    std::vector<Vertex> pred(dist.size());
    const int s = wg.grid().index(r.cells.front().i, r.cells.front().j), t = wg.grid().index(r.target.i, r.target.j);
    std::vector<double> btimes;
    double bcost = 0;
    for (int k = 0; k < (res == 0.05 ? 50 : 5); ++k) {
      const auto t0 = Clock::now();
      bcost = boost_query(graph, wg.grid().nx, s, t, dist, cost, pred);
      btimes.push_back(us_since(t0));
    }
    std::sort(btimes.begin(), btimes.end());
    const double boost_us = btimes[btimes.size() / 2];
    core::SetpointSelector sel(m, {}, 0.338, core::RsLimits{});  // the experiment's r_i, r_o
    sel.set_path(r.points, 0.0);
    const int ticks = 2000;
    const auto ts = Clock::now();
    double acc = 0;
    for (int k = 0; k < ticks; ++k) {
      const core::Vec2 x(1.0 + 1.5 * k / ticks, 1.0 + 1.4 * k / ticks);  // along the approach to the door
      acc += sel.update(x, k * 0.02).x_sp.x();
    }
    const double tick_us = us_since(ts) / ticks;
    std::printf(
        "door_room_%gcm  nodes %dx%d  map to first path %.1f ms (weight grid %.1f ms, planner set-up %.1f ms, first "
        "plan %.2f ms)  plan p50 %.1f us (%zu expansions, %zu points)  boost p50 %.1f us (cost %s)  speed-up "
        "%.1fx  setpoint tick %.1f us%s\n",
        res * 100, wg.grid().nx, wg.grid().ny, build_ms + setup_ms + first_ms, build_ms, setup_ms, first_ms,
        times[times.size() / 2], r.expansions, r.points.size(), boost_us,
        std::abs(bcost - r.cost) < 1e-6 * r.cost ? "equal" : "DIFFERENT", boost_us / times[times.size() / 2], tick_us,
        acc == 0 ? " " : "");
  }
  // 5. Re-planning while r_s changes (the influenced mode of Fig. 7: every r_s step rebuilds the
  // weight grid and plans again) on a 1000 x 1000 node map: a 10 m room at 1 cm with the door
  // experiment's wall (a 0.7 m opening at y = 5). r_s steps through the 12 levels from r_o down to
  // r_i and back up, as the operator's gestures would; each step as path_generator does it.
  if (want("replan_1000x1000_influenced")) {
    const auto m = core::ObstacleMap::from_segments({{{0, 5}, {4.65, 5}}, {{5.35, 5}, {10, 5}}},
                                                    core::Bounds{{0, 0}, {10, 10}}, 0.01, true);
    const core::TravelWeightParams wp;
    std::vector<double> levels;
    for (int k = 11; k >= 0; --k) levels.push_back(wp.r_i + (wp.r_o - wp.r_i) * k / 11.0);
    for (int k = 1; k <= 11; ++k) levels.push_back(wp.r_i + (wp.r_o - wp.r_i) * k / 11.0);
    std::vector<double> total, grid_ms, ctor_ms, plan_ms, inc_total, inc_grid, inc_update, inc_plan;
    std::size_t expansions = 0;
    int reached = 0, equal = 0;
    auto ms = [](Clock::time_point a, Clock::time_point b) {
      return std::chrono::duration<double, std::milli>(b - a).count();
    };
    // As path_generator re-plans: one grid and planner, updated where r_s changed traversability.
    core::WeightGrid live(m, wp, core::RsMode::InfluencedByRs, levels.front());
    core::AStarPlanner live_planner(live);
    for (double r_s : levels) {
      // From scratch: a new weight grid and planner at r_s (what the node did before).
      const auto t0 = Clock::now();
      const core::WeightGrid wg(m, wp, core::RsMode::InfluencedByRs, r_s);
      const auto t1 = Clock::now();
      core::AStarPlanner p(wg);
      const auto t2 = Clock::now();
      const auto r = p.plan(core::Vec2(2.0, 2.0), core::Vec2(8.0, 8.0));
      const auto t3 = Clock::now();
      grid_ms.push_back(ms(t0, t1));
      ctor_ms.push_back(ms(t1, t2));
      plan_ms.push_back(ms(t2, t3));
      total.push_back(ms(t0, t3));
      expansions = std::max(expansions, r.expansions);
      reached += r.status == core::PlanStatus::Reached;
      // Incremental: the same step on the live grid and planner.
      const auto u0 = Clock::now();
      const auto changed = live.set_r_s(r_s);
      const auto u1 = Clock::now();
      live_planner.update(changed);
      const auto u2 = Clock::now();
      const auto ri = live_planner.plan(core::Vec2(2.0, 2.0), core::Vec2(8.0, 8.0));
      const auto u3 = Clock::now();
      inc_grid.push_back(ms(u0, u1));
      inc_update.push_back(ms(u1, u2));
      inc_plan.push_back(ms(u2, u3));
      inc_total.push_back(ms(u0, u3));
      equal += ri.status == r.status && ri.cost == r.cost && ri.cells.size() == r.cells.size() &&
               ri.expansions == r.expansions;
    }
    auto pct = [](std::vector<double> v, double q) {
      std::sort(v.begin(), v.end());
      return v[std::min(v.size() - 1, static_cast<std::size_t>(q * v.size()))];
    };
    std::printf(
        "replan_1000x1000_influenced  nodes 1001x1001  %zu re-plans (%d through the opening)  per re-plan p50 %.1f ms "
        "p99 %.1f ms  (weight grid p50 %.1f ms, planner set-up %.1f ms, search %.1f ms; most expansions %zu)  goal "
        "p99 <= 20 ms (50 Hz)\n",
        total.size(), reached, pct(total, 0.5), pct(total, 0.99), pct(grid_ms, 0.5), pct(ctor_ms, 0.5),
        pct(plan_ms, 0.5), expansions);
    std::printf(
        "replan_1000x1000_influenced  incremental (WeightGrid::set_r_s + AStarPlanner::update, as path_generator): "
        "p50 %.1f ms p99 %.1f ms  (grid %.1f ms, update %.1f ms, search %.1f ms)  identical plans %d of %zu\n",
        pct(inc_total, 0.5), pct(inc_total, 0.99), pct(inc_grid, 0.5), pct(inc_update, 0.5), pct(inc_plan, 0.5), equal,
        total.size());
  }
  return 0;
}

int main(int argc, char** argv) {
  // Every failure is one line and exit 2, never an uncaught exception (a missing or malformed
  // map or scenario file, a number that is not one).
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_planner: error: %s\n", e.what());
    return 2;
  }
}
