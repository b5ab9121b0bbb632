// The lockstep runner (the Monte Carlo engine) on fixed seeds: statistics of the attentive and
// absent operators, determinism, and the disturbance sweep's monotone trend.
#include <gtest/gtest.h>

#include "bilateral_app/lockstep.hpp"
#include "bilateral_app/params.hpp"

namespace app = bilateral::app;
namespace core = bilateral::core;

namespace {
struct Fixture {
  app::Scenario sc = app::load_scenario(std::string(CONFIG_DIR) + "/scenarios/door.yaml");
  app::LockstepConfig cfg;
  std::unique_ptr<core::WeightGrid> grid;
  explicit Fixture(const std::string& profile) {
    const std::string d = std::string(CONFIG_DIR) + "/components/";
    const auto planner = app::planner_config(bilateral::io::YamlDoc::load(d + "path_generator.yaml"), sc);
    cfg.weights = planner.weights;
    cfg.astar = planner.astar;
    cfg.selector = app::selector_config(bilateral::io::YamlDoc::load(d + "setpoint_selector.yaml")).params;
    cfg.controller = app::controller_config(bilateral::io::YamlDoc::load(d + "position_controller.yaml")).params;
    cfg.model = app::sim_config(bilateral::io::YamlDoc::load(d + "uav_sim.yaml"), sc).model;
    cfg.op = app::operator_config(bilateral::io::YamlDoc::load(d + "operator_sim.yaml"), sc, profile).params;
    cfg.timeout = sc.trial_timeout_s;
    grid = std::make_unique<core::WeightGrid>(sc.map, cfg.weights, planner.mode, sc.r_o);
  }
  app::TrialResult trial(int k, uint64_t seed) {
    const app::TrialPlan plan = app::make_trial_plan(sc, 2, seed * 1000003ull + k);
    return app::run_lockstep_trial(sc, *grid, cfg, plan.start, plan.targets[0], seed * 7919ull + k);
  }
};
}  // namespace

TEST(Lockstep, AttentiveOperatorFixedSeedStatistics) {
  Fixture f("attentive");
  int reached = 0, collisions = 0, help = 0, passages = 0;
  double worst = 1e9;
  for (int k = 0; k < 60; ++k) {
    const auto r = f.trial(k, 11);
    reached += r.reached;
    collisions += r.collisions;
    help += r.help_requests;
    passages += r.passed;
    worst = std::min(worst, r.min_clearance);
    EXPECT_GE(r.help_requests, 1) << "trial " << k << ": the door always needs the operator";
    EXPECT_GE(r.interventions, 2) << "trial " << k;
  }
  EXPECT_EQ(reached, 60);
  EXPECT_EQ(passages, 60);
  EXPECT_EQ(collisions, 0);
  EXPECT_GT(worst, 0.26);
  EXPECT_LT(help, 60 * 3) << "mostly one request per trial";
}

TEST(Lockstep, AbsentOperatorStopsAndAsksForHelpRepeatedlyWithoutCollision) {
  Fixture f("absent");
  f.cfg.timeout = 30;
  for (int k = 0; k < 10; ++k) {
    const auto r = f.trial(k, 5);
    EXPECT_FALSE(r.reached);
    EXPECT_FALSE(r.passed);
    EXPECT_EQ(r.collisions, 0);
    EXPECT_GE(r.min_clearance, 0.5) << "it never comes close to the walls at r_s = 0.62";
    EXPECT_GE(r.help_requests, 5) << "every 3 s after the first request";
    EXPECT_EQ(r.interventions, 0);
  }
}

TEST(Lockstep, SameSeedSameOutcome) {
  Fixture f("attentive");
  const auto a = f.trial(3, 99), b = f.trial(3, 99);
  EXPECT_EQ(a.time_to_target, b.time_to_target);
  EXPECT_EQ(a.min_clearance, b.min_clearance);
  EXPECT_EQ(a.help_requests, b.help_requests);
  const auto c = f.trial(3, 100);
  EXPECT_NE(a.min_clearance, c.min_clearance);
}

TEST(Lockstep, StrongerDisturbanceBreachesTheSafetyBandDeeper) {
  Fixture f("attentive");
  auto worst_incursion = [&](double intensity) {
    f.cfg.model.disturbance_intensity = intensity;
    double w = 0;
    for (int k = 0; k < 30; ++k) w = std::max(w, f.trial(k, 3).max_incursion);
    return w;
  };
  const double none = worst_incursion(0.0), nominal = worst_incursion(1.0), strong = worst_incursion(4.0);
  EXPECT_LT(none, 0.01) << "without disturbance the UAV stays outside the r_s band";
  EXPECT_GT(nominal, none);
  EXPECT_GT(strong, nominal);
}
