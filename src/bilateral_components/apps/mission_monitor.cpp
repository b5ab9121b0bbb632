// mission_monitor: the experiment's referee. Watches the contract topics and judges each trial
// with the TrialReferee (the same class the Monte Carlo runner uses): the verdict is measured
// from every state sample against the map and from uav_sim's reliable crash reports, and
// compared with what the trial should end as (the scenario's `expect`, or derived from the map
// for random trials; an absent operator implies `blocked` where the target needs help).
// Prints progress, writes trials.csv and summary.json to --out, prints one JSON line, and exits
// 0 exactly when every trial ended as expected and no trial had a contact. A crash ends the run.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>

#include "bilateral_app/component.hpp"
#include "bilateral_app/convert.hpp"
#include "bilateral_app/run_summary.hpp"
#include "bilateral_app/scenario.hpp"
#include "bilateral_app/trial_referee.hpp"
#include "bilateral_core/safety_limits.hpp"
#include "bilateral_dds/pubsub.hpp"
#include "bilateral_io/config_error.hpp"

namespace bd = bilateral::dds;
namespace core = bilateral::core;
namespace app = bilateral::app;
namespace WC = bilateral_msgs::msg::Warning_Constants;
namespace GC = bilateral_msgs::msg::Gesture_Constants;

int main(int argc, char** argv) {
  bd::NodeOptions opts;
  opts.name = "mission_monitor";
  std::string scenario_file = app::default_scenario(), out_dir, profile = "attentive";
  int trials = 1, seed = 1;
  double timeout = -1, start_timeout = 20;
  bd::ArgParser p("mission_monitor",
                  "Judges the trials of a run from the topics and the map, and prints one JSON line\n"
                  "(keys in docs/components.md). Exit 0 when every trial ended as expected without contact.");
  p.option("--scenario", "FILE", "scenario (default " + scenario_file + ")", &scenario_file);
  p.option("--trials", "N", "number of trials (default 1)", &trials);
  p.option("--seed", "N", "seed of the trial plan (default 1)", &seed);
  p.option("--operator", "PROFILE",
           "attentive (default), slow, absent or human: absent expects 'blocked' where "
           "a target needs help",
           &profile);
  p.option("--out", "DIR", "write trials.csv and summary.json here", &out_dir);
  p.option("--trial-timeout", "SECONDS", "per-trial limit (default: the scenario's trial_timeout_s)", &timeout);
  p.option("--start-timeout", "SECONDS", "limit for the first target to appear (default 20)", &start_timeout);
  p.dds_options(&opts);
  p.parse(argc, argv);
  return app::run_component("mission_monitor", [&] {
    if (profile != "attentive" && profile != "slow" && profile != "absent" && profile != "human") {
      throw bilateral::io::ConfigError("--operator", "", "'" + profile + "' is not attentive, slow, absent or human");
    }
    if (trials < 1) throw bilateral::io::ConfigError("--trials", "", "must be at least 1");
    if (timeout != -1 && !(timeout > 0)) throw bilateral::io::ConfigError("--trial-timeout", "", "must be positive");
    const app::Scenario sc = app::load_scenario(scenario_file);
    const app::TrialPlan plan = app::make_trial_plan(sc, trials, static_cast<uint64_t>(seed));
    const bool absent = profile == "absent";
    app::TargetAnalyser analyser(sc);
    app::TrialReferee referee(sc, app::RefereeParams::from(sc, timeout));
    std::vector<app::TrialVerdict> verdicts(plan.targets.size());
    for (std::size_t k = 0; k < verdicts.size(); ++k) verdicts[k].target = plan.targets[k];

    bd::Node node(opts);
    std::mutex m;
    int current = -1;          // trial in progress (or last begun)
    int judged = -1;           // last trial whose verdict was stored
    int selector_reached = 0;  // TARGET_REACHED warnings (the executor's own end of a trial)
    int settle_from = 0;       // ... their count when the current trial began
    std::optional<core::Vec2> x_c;
    double r_s = sc.r_o;
    const double t0 = app::mono_now();

    bd::Subscriber<geometry_msgs::msg::PointStamped> target_sub(
        node, "/uav/target", bd::QosClass::Latched, [&](const geometry_msgs::msg::PointStamped& tp) {
          std::lock_guard<std::mutex> lock(m);
          const core::Vec2 t = app::vec2(tp.point());
          for (std::size_t k = 0; k < verdicts.size(); ++k) {
            if (static_cast<int>(k) > current && (t - verdicts[k].target).norm() < 0.05) {
              if (referee.active()) {  // the operator moved on before this trial ended
                referee.abort(app::mono_now());
                verdicts[current] = referee.verdict();
                judged = current;
              }
              current = static_cast<int>(k);
              const core::Vec2 start = x_c.value_or(plan.start.head<2>());
              const app::TargetAnalysis a = analyser.analyse(start, t);
              const app::Outcome expected = app::expected_outcome(sc, trials <= 1, a, absent, analyser);
              referee.begin(app::mono_now(), start, t, a, expected);
              settle_from = selector_reached;
              std::fprintf(stderr, "[mission_monitor] trial %zu/%zu: target (%.2f, %.2f), expected %s%s\n", k + 1,
                           verdicts.size(), t.x(), t.y(), app::to_string(expected),
                           a.reachable ? "" : " (unreachable: redefined by the map)");
              break;
            }
          }
        });
    bd::Subscriber<nav_msgs::msg::Odometry> state_sub(
        node, "/uav/state", bd::QosClass::StateStream, [&](const nav_msgs::msg::Odometry& o) {
          std::lock_guard<std::mutex> lock(m);
          x_c = app::vec2(o.pose().pose().position());
          const auto& v = o.twist().twist().linear();
          referee.on_state(app::mono_now(), *x_c, std::hypot(v.x(), v.y()));
        });
    bd::Subscriber<bilateral_msgs::msg::Warning> warn_sub(
        node, "/uav/warning", bd::QosClass::Event, [&](const bilateral_msgs::msg::Warning& w) {
          std::lock_guard<std::mutex> lock(m);
          if (w.code() == WC::HELP_REQUESTED_BLOCKED) referee.on_help(app::mono_now(), w.active());
          if (w.code() == WC::TARGET_REACHED && w.active()) ++selector_reached;
          if (w.code() == WC::COLLISION && w.active()) {
            double speed = 0;
            const auto at = w.text().find(" at ");
            if (at != std::string::npos) speed = std::strtod(w.text().c_str() + at + 4, nullptr);
            referee.on_collision_report(app::mono_now(), app::vec2(w.position()), speed);
          }
        });
    bd::Subscriber<bilateral_msgs::msg::Gesture> gesture_sub(node, "/operator/gesture", bd::QosClass::EventKeepAll,
                                                             [&](const bilateral_msgs::msg::Gesture& g) {
                                                               std::lock_guard<std::mutex> lock(m);
                                                               if (referee.active() && g.gesture() == GC::FIST)
                                                                 referee.on_intervention();
                                                             });
    bd::Subscriber<bilateral_msgs::msg::SafetyDistance> rs_sub(node, "/uav/safety_distance", bd::QosClass::Latched,
                                                               [&](const bilateral_msgs::msg::SafetyDistance& s) {
                                                                 std::lock_guard<std::mutex> lock(m);
                                                                 if (!core::RsLimits{sc.r_i, sc.r_o}.accepts(s.r_s()))
                                                                   return;  // never in force
                                                                 r_s = s.r_s();
                                                                 referee.on_r_s(r_s);
                                                               });

    bool no_start = false, interrupted = false;
    double last_progress = 0;
    double settle_until = -1;
    while (true) {
      const bool stop = bd::wait_for_shutdown(std::chrono::milliseconds(20));
      std::lock_guard<std::mutex> lock(m);
      const double t = app::mono_now();
      if (stop) {
        interrupted = true;
        referee.abort(t);
      }
      referee.tick(t);
      if (current >= 0 && current > judged && referee.finished()) {
        verdicts[current] = referee.verdict();
        judged = current;
        const auto& v = verdicts[current];
        std::fprintf(stderr, "[mission_monitor] trial %d: %s after %.1f s (expected %s)\n", current + 1,
                     app::to_string(v.outcome), v.time_to_goal(), app::to_string(v.expected));
        if (v.collided()) {
          std::fprintf(stderr, "[mission_monitor] crash: the run ends here\n");
          break;
        }
        if (current + 1 == static_cast<int>(verdicts.size())) {
          // The verdict is ours; the run still ends after the executor's own end-of-trial
          // event (its target tolerance is tighter than the reach tolerance), so the recording
          // holds it. Bounded: 3 s.
          if (v.outcome == app::Outcome::Reached || v.outcome == app::Outcome::Redefined) {
            settle_until = t + 3.0;
          } else {
            break;
          }
        }
      }
      if (settle_until > 0) {
        if (selector_reached > settle_from) break;
        if (t > settle_until) {
          std::fprintf(stderr, "[mission_monitor] no TARGET_REACHED from the executor within 3 s of the arrival\n");
          break;
        }
        continue;
      }
      if (stop) break;
      if (current < 0) {
        if (t - t0 > start_timeout) {
          std::fprintf(stderr, "[mission_monitor] no target within %.0f s: are the components running?\n",
                       start_timeout);
          no_start = true;
          break;
        }
        continue;
      }
      if (referee.active() && t - last_progress >= 1.0 && x_c) {
        last_progress = t;
        std::fprintf(stderr, "[mission_monitor] trial %d/%zu t=%5.1f s x_c=(%.2f, %.2f) d_obs=%.2f r_s=%.3f help=%d\n",
                     current + 1, verdicts.size(), t - referee.verdict().t_start, x_c->x(), x_c->y(),
                     sc.map.d_obs(*x_c), r_s, referee.verdict().help_requests);
      }
    }

    std::lock_guard<std::mutex> lock(m);
    const app::RunSummary s = app::summarise(verdicts);
    const std::string json = app::summary_json(s, sc.uav_radius);
    if (!out_dir.empty()) {
      std::filesystem::create_directories(out_dir);
      std::ofstream csv(out_dir + "/trials.csv");
      app::write_trials_csv(csv, verdicts, sc.uav_radius);
      std::ofstream(out_dir + "/summary.json") << json << "\n";
    }
    std::printf("%s\n", json.c_str());
    std::fflush(stdout);
    if (no_start || interrupted) return 1;
    return s.success() ? 0 : 1;
  });
}
