// Every scenario of the Moving AI subset, uniform weights: the planner's length must equal the
// published optimal length within the data's tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "bilateral_core/astar.hpp"
#include "bilateral_io/map_io.hpp"

namespace core = bilateral::core;
namespace io = bilateral::io;

namespace {
struct Case {
  const char* map;
  const char* scen;
  std::size_t count;
};
}  // namespace

class MovingAi : public ::testing::TestWithParam<Case> {};

TEST_P(MovingAi, AllScenariosMatchTheOptimalLength) {
  const std::string dir = MOVINGAI_DIR;
  const Case c = GetParam();
  const auto map = io::load_movingai_map(dir + "/" + c.map);
  const auto scen = io::load_movingai_scenarios(dir + "/" + c.scen);
  ASSERT_EQ(scen.size(), c.count);
  const core::WeightGrid wg(map, core::TravelWeightParams{}, core::RsMode::IgnoringRs, 0.0, true);
  core::AStarPlanner planner(wg);
  core::AStarOptions opt;
  opt.chi = 1.0;
  const int h = map.raster()->height;
  std::size_t matched = 0;
  for (const auto& s : scen) {
    const auto r = planner.plan(core::Cell{s.start_x, h - 1 - s.start_y}, core::Cell{s.goal_x, h - 1 - s.goal_y}, opt);
    const bool ok =
        r.status == core::PlanStatus::Reached && std::abs(r.cost - s.optimal_length) <= io::movingai_tolerance(s);
    EXPECT_TRUE(ok) << c.map << " (" << s.start_x << "," << s.start_y << ")->(" << s.goal_x << "," << s.goal_y
                    << "): got " << r.cost << ", optimal " << s.optimal_length;
    EXPECT_NEAR(r.length_m, r.cost, 1e-9) << "uniform weights: cost is the length";
    matched += ok;
  }
  EXPECT_EQ(matched, c.count);
}

INSTANTIATE_TEST_SUITE_P(Benchmarks, MovingAi,
                         ::testing::Values(Case{"arena.map", "arena.map.scen", 160},
                                           Case{"den312d.map", "den312d.map.scen", 320},
                                           Case{"Berlin_0_256.map", "Berlin_0_256.map.scen", 930},
                                           Case{"maze-32-32-2.map", "maze-32-32-2-random-1.scen", 333},
                                           Case{"room-32-32-4.map", "room-32-32-4-random-1.scen", 341},
                                           Case{"random-32-32-10.map", "random-32-32-10-random-1.scen", 461}));

TEST(MovingAiFiles, CrlfMapIsReadLikeLf) {
  const auto map = io::load_movingai_map(std::string(MOVINGAI_DIR) + "/Berlin_0_256.map");
  EXPECT_EQ(map.raster()->width, 256);
  EXPECT_EQ(map.raster()->height, 256);
}

TEST(MovingAiFiles, MissingFileNamesIt) {
  try {
    io::load_movingai_map("/nonexistent/x.map");
    FAIL();
  } catch (const io::ConfigError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/x.map: cannot open file");
  }
}
