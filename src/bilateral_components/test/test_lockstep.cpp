// The lockstep runner (the Monte Carlo engine) on fixed seeds: statistics of the attentive and
// absent operators, determinism, and the disturbance sweep's monotone trend.
#include <gtest/gtest.h>

#include "bilateral_app/lockstep.hpp"
#include "bilateral_app/params.hpp"

namespace app = bilateral::app;
namespace core = bilateral::core;

namespace {
struct Fixture {
  app::Scenario sc;
  std::unique_ptr<app::LockstepRunner> runner;
  app::LockstepConfig& cfg;
  explicit Fixture(const std::string& profile, const std::string& scenario = "door")
      : sc(app::load_scenario(std::string(CONFIG_DIR) + "/scenarios/" + scenario + ".yaml")),
        runner(std::make_unique<app::LockstepRunner>(
            sc, app::load_lockstep_config(sc, std::string(CONFIG_DIR) + "/components", profile))),
        cfg(runner->config()) {}
  app::TrialVerdict trial(int k, uint64_t seed) { return runner->run_trial(k, seed); }
};
}  // namespace

TEST(Lockstep, AttentiveOperatorFixedSeedStatistics) {
  Fixture f("attentive");
  int reached = 0, collisions = 0, help = 0, passages = 0;
  double worst = 1e9;
  for (int k = 0; k < 60; ++k) {
    const auto r = f.trial(k, 11);
    reached += r.outcome == app::Outcome::Reached;
    collisions += r.collided();
    help += r.help_requests;
    passages += app::passed(f.sc, r);
    worst = std::min(worst, r.min_clearance);
    EXPECT_GE(r.help_requests, 1) << "trial " << k << ": the door always needs the operator";
    EXPECT_GE(r.interventions, 1) << "trial " << k
                                  << ": the operator answered (raising r_s again may come after the arrival)";
  }
  EXPECT_EQ(reached, 60);
  EXPECT_EQ(passages, 60);
  EXPECT_EQ(collisions, 0);
  EXPECT_GT(worst, 0.26);
  EXPECT_LT(help, 60 * 3) << "mostly one request per trial";
}

// The slow operator (4 s to react instead of 1 s) still gets every UAV through the door, safely
// and later: the same 20 trials take on average at least 2 s longer than with the attentive one.
TEST(Lockstep, TheSlowOperatorGetsThroughLater) {
  Fixture slow("slow"), attentive("attentive");
  double t_slow = 0, t_attentive = 0;
  for (int k = 0; k < 20; ++k) {
    const auto s = slow.trial(k, 17), a = attentive.trial(k, 17);
    EXPECT_EQ(s.outcome, app::Outcome::Reached) << "trial " << k;
    EXPECT_FALSE(s.collided()) << "trial " << k;
    EXPECT_GE(s.interventions, 1) << "trial " << k;
    t_slow += s.time_to_goal();
    t_attentive += a.time_to_goal();
  }
  EXPECT_GT(t_slow / 20, t_attentive / 20 + 2.0)
      << "slow " << t_slow / 20 << " s, attentive " << t_attentive / 20 << " s";
}

TEST(Lockstep, AbsentOperatorStopsAndAsksForHelpRepeatedlyWithoutCollision) {
  Fixture f("absent");
  f.cfg.timeout = 30;
  for (int k = 0; k < 10; ++k) {
    const auto r = f.trial(k, 5);
    EXPECT_EQ(r.outcome, app::Outcome::Blocked) << "stopped and asking for help";
    EXPECT_TRUE(r.as_expected()) << "an absent operator where the door needs help: blocked is expected";
    EXPECT_FALSE(app::passed(f.sc, r));
    EXPECT_GE(r.min_clearance, 0.5) << "it never comes close to the walls at r_s = 0.62";
    EXPECT_GE(r.help_requests, 5) << "every 3 s after the first request";
    EXPECT_EQ(r.interventions, 0);
  }
}

TEST(Lockstep, SameSeedSameOutcome) {
  Fixture f("attentive");
  const auto a = f.trial(3, 99), b = f.trial(3, 99);
  EXPECT_EQ(a.time_to_goal(), b.time_to_goal());
  EXPECT_EQ(a.min_clearance, b.min_clearance);
  EXPECT_EQ(a.help_requests, b.help_requests);
  const auto c = f.trial(3, 100);
  EXPECT_NE(a.min_clearance, c.min_clearance);
}

// Intensities 0, 2 and 4: since the planner jumps across the weight-1 room (its paths are the
// diagonal-first ones among the equal-cost paths there), 30 trials at the nominal intensity 1
// no longer enter the r_s band at all (measured: 0 m; at 2: 0.018 m; at 4: 0.064 m).
TEST(Lockstep, StrongerDisturbanceBreachesTheSafetyBandDeeper) {
  Fixture f("attentive");
  auto worst_incursion = [&](double intensity) {
    f.cfg.sim.model.disturbance_intensity = intensity;
    double w = 0;
    for (int k = 0; k < 30; ++k) w = std::max(w, f.trial(k, 3).max_incursion);
    return w;
  };
  const double none = worst_incursion(0.0), moderate = worst_incursion(2.0), strong = worst_incursion(4.0);
  EXPECT_LT(none, 0.01) << "without disturbance the UAV stays outside the r_s band";
  EXPECT_GT(moderate, none);
  EXPECT_GT(strong, moderate);
}

TEST(Lockstep, WaitingIsSafeFiveHundredMinutesInFrontOfAHalfMetreGap) {
  // The room with a 0.50 m opening: every target behind it is unreachable and redefined to a
  // point the UAV can hold. 500 trials of 60 s each, the whole minute held, for the attentive
  // and the absent operator: no contact at the default disturbance.
  for (const char* profile : {"attentive", "absent"}) {
    Fixture f(profile, "narrow_gap");
    f.cfg.timeout = 60;
    f.cfg.run_to_timeout = true;
    int contacts = 0, redefined = 0;
    double worst = 1e9;
    for (int k = 0; k < 500; ++k) {
      const auto r = f.trial(k, 21);
      contacts += r.collided();
      redefined += r.outcome == app::Outcome::Redefined;
      worst = std::min(worst, r.min_clearance);
      EXPECT_EQ(r.end.y() < 3.0, r.start.y() < 3.0) << "trial " << k << ": never on the other side";
    }
    EXPECT_EQ(contacts, 0) << profile;
    EXPECT_EQ(redefined, 500) << profile;
    EXPECT_GT(worst, 0.26 + 0.2) << profile << ": it holds well away from the gap's edges";
  }
}

// The fleet sweep (monte_carlo --uavs): two UAVs sharing the door room, each its own start and
// target, both crossing the same way at the same time, every node bound under its namespace on
// one bus. With keep_apart (the default) no trial ends in contact and every UAV arrives; the
// same trials with the other UAVs invisible to the planner and the executor (keep_apart false)
// end in contact (the mutation the test must tell apart). Deterministic: a trial run twice
// gives the same verdicts.
TEST(Lockstep, AFleetSharingTheRoomKeepsApartAndWithoutKeepingApartItCollides) {
  Fixture f("attentive");
  int contacts = 0, reached = 0;
  double closest = 1e9;
  for (int k = 0; k < 12; ++k) {
    const auto v = f.runner->run_fleet_trial(k, 5, 2);
    ASSERT_EQ(v.size(), 2u);
    for (const auto& u : v) {
      contacts += u.uav_contact;
      reached += u.outcome == app::Outcome::Reached;
      closest = std::min(closest, u.min_separation);
      EXPECT_FALSE(u.collided()) << "trial " << k;
    }
    EXPECT_NE(v[0].start, v[1].start);
  }
  EXPECT_EQ(contacts, 0);
  EXPECT_EQ(reached, 24);
  EXPECT_GT(closest, 0.0);
  EXPECT_LT(closest, 1.0) << "they met: the trials test keeping apart";
  const auto again = f.runner->run_fleet_trial(3, 5, 2);
  const auto first = f.runner->run_fleet_trial(3, 5, 2);
  EXPECT_EQ(again[1].t_end, first[1].t_end);
  EXPECT_EQ(again[1].min_separation, first[1].min_separation);

  Fixture blind("attentive");
  blind.cfg.planner.keep_apart = false;
  blind.cfg.selector.keep_apart = false;
  int blind_contacts = 0;
  for (int k = 0; k < 12; ++k)
    for (const auto& u : blind.runner->run_fleet_trial(k, 5, 2)) blind_contacts += u.uav_contact;
  EXPECT_GE(blind_contacts, 12) << "without keeping apart, they meet in the door";
}
