// mission_monitor: the experiment's referee. Watches the contract topics, judges each trial
// (target reached, collisions, closest approach, help requests, operator interventions, time
// to target), prints progress, writes trials.csv and summary.json to --out, prints one JSON
// line and exits 0 only when every trial reached its target without a collision.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>

#include "bilateral_app/component.hpp"
#include "bilateral_app/convert.hpp"
#include "bilateral_app/scenario.hpp"
#include "bilateral_dds/pubsub.hpp"

namespace bd = bilateral::dds;
namespace core = bilateral::core;
namespace app = bilateral::app;
namespace WC = bilateral_msgs::msg::Warning_Constants;
namespace GC = bilateral_msgs::msg::Gesture_Constants;

namespace {
struct Trial {
  core::Vec2 start{0, 0}, target{0, 0};
  double t_start = -1, t_end = -1;
  bool reached = false;
  int help = 0, interventions = 0, collisions = 0;
  double min_clearance = std::numeric_limits<double>::infinity();
};
}  // namespace

int main(int argc, char** argv) {
  bd::NodeOptions opts;
  opts.name = "mission_monitor";
  std::string scenario_file = app::default_scenario(), out_dir;
  int trials = 1, seed = 1;
  double timeout = -1, reach_tolerance = 0.15, start_timeout = 20;
  bool expect_blocked = false;
  bd::ArgParser p("mission_monitor",
                  "Judges the trials of a run from the topics and prints one JSON line:\n"
                  "{\"trials\":N,\"reached\":R,\"collisions\":C,\"min_clearance_m\":D,\"uav_radius_m\":0.26,\n"
                  " \"help_requests\":H,\"operator_interventions\":I,\"mean_time_to_target_s\":T}");
  p.option("--scenario", "FILE", "scenario (default " + scenario_file + ")", &scenario_file);
  p.option("--trials", "N", "number of trials (default 1)", &trials);
  p.option("--seed", "N", "seed of the trial plan (default 1)", &seed);
  p.option("--out", "DIR", "write trials.csv and summary.json here", &out_dir);
  p.option("--trial-timeout", "SECONDS", "per-trial limit (default: the scenario's trial_timeout_s)", &timeout);
  p.option("--start-timeout", "SECONDS", "limit for the first target to appear (default 20)", &start_timeout);
  p.option("--reach-tolerance", "METRES", "distance that counts as reached (default 0.15)", &reach_tolerance);
  p.flag("--expect-blocked", "an absent operator: success = no collision and repeated help requests at timeout",
         &expect_blocked);
  p.dds_options(&opts);
  p.parse(argc, argv);
  return app::run_component("mission_monitor", [&] {
    const app::Scenario sc = app::load_scenario(scenario_file);
    const app::TrialPlan plan = app::make_trial_plan(sc, trials, static_cast<uint64_t>(seed));
    if (timeout <= 0) timeout = sc.trial_timeout_s;
    std::vector<Trial> ts(plan.targets.size());
    for (std::size_t k = 0; k < ts.size(); ++k) ts[k].target = plan.targets[k];

    bd::Node node(opts);
    std::mutex m;
    int current = -1;  // trial in progress
    std::optional<core::Vec2> x_c;
    double r_s = sc.r_o;
    bool in_contact = false;
    int selector_reached = 0;
    const double t0 = app::mono_now();

    bd::Subscriber<geometry_msgs::msg::PointStamped> target_sub(
        node, "/uav/target", bd::QosClass::Latched, [&](const geometry_msgs::msg::PointStamped& tp) {
          std::lock_guard<std::mutex> lock(m);
          const core::Vec2 t = app::vec2(tp.point());
          for (std::size_t k = 0; k < ts.size(); ++k) {
            if (static_cast<int>(k) > current && (t - ts[k].target).norm() < 0.05) {
              current = static_cast<int>(k);
              ts[k].t_start = app::mono_now();
              ts[k].start = x_c.value_or(plan.start.head<2>());
              std::fprintf(stderr, "[mission_monitor] trial %zu/%zu: target (%.2f, %.2f)\n", k + 1, ts.size(), t.x(), t.y());
              break;
            }
          }
        });
    bd::Subscriber<nav_msgs::msg::Odometry> state_sub(
        node, "/uav/state", bd::QosClass::StateStream, [&](const nav_msgs::msg::Odometry& o) {
          std::lock_guard<std::mutex> lock(m);
          x_c = app::vec2(o.pose().pose().position());
          if (current < 0) return;
          Trial& tr = ts[current];
          const double d = sc.map.d_obs(*x_c);
          tr.min_clearance = std::min(tr.min_clearance, d);
          const bool contact = d < sc.uav_radius;
          if (contact && !in_contact) ++tr.collisions;  // independent of uav_sim's own report
          in_contact = contact;
          if (!tr.reached && tr.t_end < 0 && (*x_c - tr.target).norm() < reach_tolerance) {
            tr.reached = true;
            tr.t_end = app::mono_now();
            std::fprintf(stderr, "[mission_monitor] trial %d reached in %.1f s\n", current + 1, tr.t_end - tr.t_start);
          }
        });
    bd::Subscriber<bilateral_msgs::msg::Warning> warn_sub(
        node, "/uav/warning", bd::QosClass::Event, [&](const bilateral_msgs::msg::Warning& w) {
          std::lock_guard<std::mutex> lock(m);
          if (w.code() == WC::TARGET_REACHED) ++selector_reached;
          if (current < 0) return;
          if (w.code() == WC::HELP_REQUESTED_BLOCKED && w.active()) ++ts[current].help;
        });
    bd::Subscriber<bilateral_msgs::msg::Gesture> gesture_sub(
        node, "/operator/gesture", bd::QosClass::EventKeepAll, [&](const bilateral_msgs::msg::Gesture& g) {
          std::lock_guard<std::mutex> lock(m);
          if (current >= 0 && g.gesture() == GC::FIST) ++ts[current].interventions;
        });
    bd::Subscriber<bilateral_msgs::msg::SafetyDistance> rs_sub(
        node, "/uav/safety_distance", bd::QosClass::Latched,
        [&](const bilateral_msgs::msg::SafetyDistance& s) {
          std::lock_guard<std::mutex> lock(m);
          r_s = s.r_s();
        });

    bool failed = false;
    double last_progress = 0;
    while (!bd::wait_for_shutdown(std::chrono::milliseconds(50))) {
      std::lock_guard<std::mutex> lock(m);
      const double t = app::mono_now();
      if (current < 0) {
        if (t - t0 > start_timeout) {
          std::fprintf(stderr, "[mission_monitor] no target within %.0f s: are the components running?\n", start_timeout);
          failed = true;
          break;
        }
        continue;
      }
      Trial& tr = ts[current];
      if (tr.t_end < 0 && t - tr.t_start > timeout) {
        tr.t_end = t;
        std::fprintf(stderr, "[mission_monitor] trial %d: not reached after %.0f s\n", current + 1, timeout);
        failed = true;
        break;
      }
      if (t - last_progress >= 1.0 && x_c) {
        last_progress = t;
        std::fprintf(stderr, "[mission_monitor] trial %d/%zu t=%5.1f s x_c=(%.2f, %.2f) d_obs=%.2f r_s=%.3f help=%d\n",
                     current + 1, ts.size(), t - tr.t_start, x_c->x(), x_c->y(), sc.map.d_obs(*x_c), r_s, tr.help);
      }
      if (tr.reached && current + 1 == static_cast<int>(ts.size())) break;
    }

    std::lock_guard<std::mutex> lock(m);
    int reached = 0, collisions = 0, help = 0, interventions = 0;
    double min_clear = std::numeric_limits<double>::infinity(), time_sum = 0;
    for (const auto& tr : ts) {
      reached += tr.reached;
      collisions += tr.collisions;
      help += tr.help;
      interventions += tr.interventions;
      min_clear = std::min(min_clear, tr.min_clearance);
      if (tr.reached) time_sum += tr.t_end - tr.t_start;
    }
    char json[512];
    std::snprintf(json, sizeof json,
                  "{\"trials\":%zu,\"reached\":%d,\"collisions\":%d,\"min_clearance_m\":%.3f,\"uav_radius_m\":%.2f,"
                  "\"help_requests\":%d,\"operator_interventions\":%d,\"mean_time_to_target_s\":%.2f}",
                  ts.size(), reached, collisions, std::isfinite(min_clear) ? min_clear : -1.0, sc.uav_radius, help,
                  interventions, reached ? time_sum / reached : 0.0);
    if (!out_dir.empty()) {
      std::filesystem::create_directories(out_dir);
      std::ofstream csv(out_dir + "/trials.csv");
      csv << "trial,start_x,start_y,target_x,target_y,reached,time_to_target_s,help_requests,operator_interventions,"
             "collisions,min_clearance_m\n";
      for (std::size_t k = 0; k < ts.size(); ++k) {
        const auto& tr = ts[k];
        char row[256];
        std::snprintf(row, sizeof row, "%zu,%.3f,%.3f,%.3f,%.3f,%d,%.2f,%d,%d,%d,%.3f\n", k + 1, tr.start.x(),
                      tr.start.y(), tr.target.x(), tr.target.y(), tr.reached ? 1 : 0,
                      tr.reached ? tr.t_end - tr.t_start : -1.0, tr.help, tr.interventions, tr.collisions,
                      std::isfinite(tr.min_clearance) ? tr.min_clearance : -1.0);
        csv << row;
      }
      std::ofstream(out_dir + "/summary.json") << json << "\n";
    }
    std::printf("%s\n", json);
    std::fflush(stdout);
    if (expect_blocked) return (collisions == 0 && reached == 0 && help >= 2) ? 0 : 1;
    return (!failed && collisions == 0 && reached == static_cast<int>(ts.size())) ? 0 : 1;
  });
}
