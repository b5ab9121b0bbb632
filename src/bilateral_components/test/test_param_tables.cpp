// The declarative parameters: the shipped files load through their tables, the defaults pass
// their own ranges, --param overrides apply to their component only and are checked like file
// values, errors name the file or --param with the key and the reason, and docs/components.md
// carries exactly the tables the code has.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <tuple>
#include <sstream>

#include "bilateral_app/param_table.hpp"
#include "bilateral_app/params.hpp"
#include "bilateral_io/config_error.hpp"

namespace app = bilateral::app;
using bilateral::io::ConfigError;
using bilateral::io::YamlDoc;

namespace {
YamlDoc file(const std::string& component) {
  return YamlDoc::load(std::string(CONFIG_DIR) + "/components/" + component + ".yaml");
}
YamlDoc text(const std::string& yaml) { return YamlDoc("inline.yaml", YAML::Load(yaml)); }
const app::Scenario& door() {
  static const app::Scenario sc = app::load_scenario(std::string(CONFIG_DIR) + "/scenarios/door.yaml");
  return sc;
}
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ParamTables, EveryShippedFileLoadsAndEveryDefaultIsInItsOwnRange) {
  for (const auto& c : app::param_components()) {
    EXPECT_NO_THROW(app::Params::load(app::param_table(c), file(c))) << c;
    EXPECT_NO_THROW(app::Params::load(app::param_table(c), text("{}"))) << c << ": defaults";
  }
}

TEST(ParamTables, OverridesApplyToTheirComponentAndAreCheckedLikeFileValues) {
  const auto sel = app::selector_config(
      file("setpoint_selector"), {"setpoint_selector.r_max=0.5", "position_controller.kp=9", "uav_sim.cmd_timeout=1"});
  EXPECT_DOUBLE_EQ(sel.params.r_max, 0.5);
  const auto pc = app::controller_config(file("position_controller"), door(),
                                         {"setpoint_selector.r_max=0.5", "position_controller.kp=9"});
  EXPECT_DOUBLE_EQ(pc.params.kp, 9.0);
  EXPECT_EQ(error_of([] { app::selector_config(file("setpoint_selector"), {"setpoint_selector.r_max=-1"}); }),
            "--param: r_max: must be in (0, 10], got -1");
  EXPECT_NE(error_of([] {
              app::selector_config(file("setpoint_selector"), {"setpoint_selector.rmax=0.5"});
            }).find("--param: setpoint_selector.rmax: unknown key of setpoint_selector"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              app::selector_config(file("setpoint_selector"), {"r_max=0.5"});
            }).find("expected component.key=value"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              app::controller_config(file("position_controller"), door(), {"position_controller.trigger=sometimes"});
            }).find("'sometimes' is not one of setpoint, state"),
            std::string::npos);
}

TEST(ParamTables, FileErrorsNameTheFileTheKeyAndTheReason) {
  EXPECT_NE(error_of([] {
              app::selector_config(text("r_max: 0.6\nrmax: 1"));
            }).find("inline.yaml: rmax: unknown key of setpoint_selector"),
            std::string::npos);
  EXPECT_EQ(error_of([] { app::selector_config(text("r_max: [1, 2]")); }), "inline.yaml: r_max: must be a number");
  EXPECT_NE(error_of([] { app::feedback_config(text("cue_codes: [1, 300]")); }).find("inline.yaml: cue_codes"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              app::task_manager_config(text("hand_to_map: {offset: [1], scale: 1}"));
            }).find("inline.yaml: hand_to_map.offset: must be [x, y]"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              app::task_manager_config(text("hand_to_map: {shift: 1}"));
            }).find("inline.yaml: hand_to_map.shift: unknown key"),
            std::string::npos);
}

// The model integrates validly only in steps under half its shortest time constant (the
// attitude lag, 0.15 s): 10 Hz is refused with the reason and the rate it needs (13.3 Hz).
TEST(ParamTables, APhysicsRateTheIntegrationCannotFollowIsRefused) {
  const app::Scenario& sc = door();
  const std::string why = error_of([&] {
    app::sim_config(file("uav_sim"), sc, {"uav_sim.physics_rate_hz=10", "uav_sim.state_rate_hz=10"});
  });
  EXPECT_NE(why.find("physics_rate_hz"), std::string::npos) << why;
  EXPECT_NE(why.find("at least 13.33 Hz"), std::string::npos) << why;
  EXPECT_NO_THROW(app::sim_config(file("uav_sim"), sc, {"uav_sim.physics_rate_hz=20", "uav_sim.state_rate_hz=10"}));
}

// The operator profiles read their reaction time from the file: slow 4 s, attentive 1 s,
// absent never (the SimulatedOperator tests show what each does with it).
TEST(ParamTables, TheOperatorProfilesTakeTheirReactionTimesFromTheFile) {
  EXPECT_DOUBLE_EQ(app::operator_config(file("operator_sim"), door(), "slow").params.reaction_time, 4.0);
  EXPECT_DOUBLE_EQ(app::operator_config(file("operator_sim"), door(), "attentive").params.reaction_time, 1.0);
  EXPECT_LT(app::operator_config(file("operator_sim"), door(), "absent").params.reaction_time, 0.0);
  EXPECT_DOUBLE_EQ(app::operator_config(file("operator_sim"), door(), "slow", {"operator_sim.reaction_time.slow=6"})
                       .params.reaction_time,
                   6.0);
}

TEST(ParamTables, TheDocsCarryExactlyTheTablesOfTheCode) {
  std::ifstream in(std::string(DOCS_DIR) + "/components.md");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string docs = ss.str();
  for (const auto& c : app::param_components()) {
    const std::string block = "#### " + c + "\n\n" + app::params_markdown(app::param_table(c));
    EXPECT_NE(docs.find(block), std::string::npos)
        << c << ": docs/components.md is out of date; regenerate with install/bin/bilateral_params --markdown";
  }
}

// One range per parameter: every value the table accepts, the component's loader (the table and
// then the core's own checks) accepts too, up to both ends of the range, and the first value
// beyond an end is refused. A core check narrower than the table (as relocation_margin's [0, 0.1]
// once was beside the table's [0, 1]) fails here. The keys whose range is further limited by
// another parameter are listed with that relation, and are tested at the ends the relation allows.
TEST(ParamTables, TheLoadersAcceptExactlyTheTablesRanges) {
  using Loader = std::function<void(const app::Overrides&)>;
  const std::map<std::string, Loader> loaders = {
      {"path_generator", [](const app::Overrides& o) { app::planner_config(file("path_generator"), door(), o); }},
      {"setpoint_selector", [](const app::Overrides& o) { app::selector_config(file("setpoint_selector"), o); }},
      {"position_controller",
       [](const app::Overrides& o) { app::controller_config(file("position_controller"), door(), o); }},
      {"uav_sim", [](const app::Overrides& o) { app::sim_config(file("uav_sim"), door(), o); }},
      {"operator_sim",
       [](const app::Overrides& o) { app::operator_config(file("operator_sim"), door(), "attentive", o); }},
      {"parameter_handler",
       [](const app::Overrides& o) { app::parameter_handler_config(file("parameter_handler"), door(), o); }},
      {"feedback_generator", [](const app::Overrides& o) { app::feedback_config(file("feedback_generator"), o); }},
      {"task_manager", [](const app::Overrides& o) { app::task_manager_config(file("task_manager"), o); }},
  };
  // key -> the ends the relation allows with the shipped files and the door scenario.
  const std::map<std::string, std::pair<double, double>> related = {
      {"path_generator.alpha", {0, 49}},               // alpha <= 99 - beta (beta 50)
      {"path_generator.beta", {1, 50}},                // beta <= 99 - alpha (alpha 49)
      {"parameter_handler.initial_level", {-1, 11}},   // below the scenario's 12 levels
      {"operator_sim.min_level", {0, 11}},             // at most the top level (levels - 1)
      {"uav_sim.physics_rate_hz", {100, 10000}},       // >= state_rate_hz (100) and 2 / tau_tilt
      {"uav_sim.state_rate_hz", {1e-3, 200}},          // <= physics_rate_hz (200)
      {"uav_sim.model.tau_tilt", {0.01, 10}},          // physics step (5 ms) <= tau / 2
      {"uav_sim.model.tau_vz", {0.01, 10}},            // the same
      {"uav_sim.model.tau_yaw", {0.01, 10}},           // the same
      {"uav_sim.model.disturbance_tau", {0.01, 100}},  // the same
  };
  int checked = 0;
  for (const auto& c : app::param_components()) {
    ASSERT_TRUE(loaders.count(c)) << c << " has no loader in this test";
    for (const auto& s : app::param_table(c).params) {
      if (s.kind != app::ParamKind::Real && s.kind != app::ParamKind::Integer) continue;
      const std::string key = c + "." + s.key;
      auto loads = [&](double v) {
        std::ostringstream os;
        os.precision(17);
        os << v;
        return error_of([&] { loaders.at(c)({key + "=" + os.str()}); });
      };
      const double step = s.kind == app::ParamKind::Integer ? 1.0 : 1e-9 * std::max(1.0, std::fabs(s.max));
      double lo = s.min_exclusive ? s.min + step : s.min, hi = s.max;
      if (related.count(key)) std::tie(lo, hi) = related.at(key);
      ASSERT_TRUE(std::isfinite(lo) && std::isfinite(hi)) << key << ": every number has a finite range";
      EXPECT_EQ(loads(lo), "") << key << " = " << lo << " is in the table's range";
      EXPECT_EQ(loads(hi), "") << key << " = " << hi << " is in the table's range";
      if (!related.count(key)) {
        EXPECT_NE(loads(s.max + std::max(step, 1e-6 * std::fabs(s.max))), "") << key << " above its range";
        EXPECT_NE(loads(s.min_exclusive ? s.min : s.min - std::max(step, 1e-6 * std::max(1.0, std::fabs(s.min)))), "")
            << key << " below its range";
      }
      ++checked;
    }
  }
  EXPECT_GE(checked, 60) << "every numeric parameter of the tables";
}
