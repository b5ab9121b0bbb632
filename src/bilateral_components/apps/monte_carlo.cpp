// monte_carlo: many trials of a scenario in lockstep simulated time with the same node classes,
// the same parameter files and the same referee as the DDS components (LockstepRunner), far
// faster than real time. Reports the launch scripts' JSON line plus the crash rate with its 95 % Wilson
// interval, passages and help requests per trial; --sweep repeats it over disturbance
// intensities. Runs on every core (--threads) and, started by mpirun, shards the trials over
// the ranks and prints one merged table. Every trial is seeded by (seed, trial index) only, so
// the table is the same for any number of threads or ranks. --uavs N flies a fleet sharing the
// room in every trial (each UAV an obstacle of the others' planners; their separation judged
// by each UAV's mission_monitor), one row per UAV and trial.
#include <atomic>
#include <cmath>
#include <limits>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <thread>

#include "bilateral_app/component.hpp"
#include "bilateral_app/lockstep.hpp"
#include "bilateral_app/params.hpp"
#include "bilateral_app/run_summary.hpp"

#ifdef BILATERAL_WITH_MPI
#include <mpi.h>
#endif

namespace bd = bilateral::dds;
namespace core = bilateral::core;
namespace app = bilateral::app;

namespace {
// A verdict as numbers, so ranks can merge theirs with one reduction (each trial has one owner;
// the others contribute zeros).
constexpr int kFields = 22;
void pack(const app::TrialVerdict& v, double* f) {
  const double vals[kFields] = {1.0,
                                static_cast<double>(v.outcome),
                                static_cast<double>(v.expected),
                                v.start.x(),
                                v.start.y(),
                                v.target.x(),
                                v.target.y(),
                                v.goal.x(),
                                v.goal.y(),
                                v.end.x(),
                                v.end.y(),
                                v.t_start,
                                v.t_end,
                                static_cast<double>(v.help_requests),
                                static_cast<double>(v.interventions),
                                v.crash_reported ? 1.0 : 0.0,
                                v.impact_speed,
                                v.min_clearance,
                                v.max_incursion,
                                std::isfinite(v.min_separation) ? v.min_separation : 0.0,
                                v.uav_contact ? 1.0 : 0.0,
                                std::isfinite(v.min_separation) ? 1.0 : 0.0};
  std::copy(vals, vals + kFields, f);
}
app::TrialVerdict unpack(const double* f) {
  app::TrialVerdict v;
  v.outcome = static_cast<app::Outcome>(static_cast<int>(f[1]));
  v.expected = static_cast<app::Outcome>(static_cast<int>(f[2]));
  v.start = {f[3], f[4]};
  v.target = {f[5], f[6]};
  v.goal = {f[7], f[8]};
  v.end = {f[9], f[10]};
  v.t_start = f[11];
  v.t_end = f[12];
  v.help_requests = static_cast<int>(f[13]);
  v.interventions = static_cast<int>(f[14]);
  v.crash_reported = f[15] != 0;
  v.impact_speed = f[16];
  v.min_clearance = f[17];
  v.max_incursion = f[18];
  v.min_separation = f[21] != 0 ? f[19] : std::numeric_limits<double>::infinity();  // none seen: infinity
  v.uav_contact = f[20] != 0;
  return v;
}

// Trials k = rank, rank + ranks, ... of this process, on `threads` threads; verdicts by index
// (a fleet: UAV u of trial k at k * uavs + u).
std::vector<double> run_shard(const app::Scenario& sc, const app::LockstepConfig& cfg, int trials, uint64_t seed,
                              int rank, int ranks, int threads, bool plan, int uavs) {
  std::vector<double> packed(static_cast<std::size_t>(trials) * uavs * kFields, 0.0);
  std::atomic<int> next{rank};
  std::vector<std::thread> pool;
  std::exception_ptr failure;
  std::mutex failure_m;
  for (int w = 0; w < threads; ++w) {
    pool.emplace_back([&, w] {
      try {
        app::LockstepRunner runner(sc, cfg);
        if (plan) {  // one series, trial after trial, as the live run flies it: rank 0, one thread
          if (rank != 0 || w != 0) return;
          const auto verdicts = runner.run_plan(trials, seed);
          for (int k = 0; k < trials; ++k)
            pack(verdicts[static_cast<std::size_t>(k)], &packed[static_cast<std::size_t>(k) * kFields]);
          return;
        }
        for (int k = next.fetch_add(ranks); k < trials; k = next.fetch_add(ranks)) {
          if (uavs == 1) {
            pack(runner.run_trial(k, seed), &packed[static_cast<std::size_t>(k) * kFields]);
            continue;
          }
          const auto verdicts = runner.run_fleet_trial(k, seed, uavs);
          for (int u = 0; u < uavs; ++u)
            pack(verdicts[static_cast<std::size_t>(u)], &packed[(static_cast<std::size_t>(k) * uavs + u) * kFields]);
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(failure_m);
        failure = std::current_exception();
      }
    });
  }
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  return packed;
}

int env_int(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::atoi(v) : fallback;
}
}  // namespace

int main(int argc, char** argv) {
  std::string scenario_file = app::default_scenario(), config_dir, profile = "attentive", sweep, csv_path;
  std::string intensity;
  int trials = 1000, seed = 1, threads = 0, uavs = 1;
  double timeout = -1;
  bd::ArgParser p("monte_carlo",
                  "Lockstep Monte Carlo runner (no DDS): N random trials of a scenario with the node classes,\n"
                  "the parameter files and the referee of the components. One JSON line per intensity.\n"
                  "Under mpirun the trials are sharded over the ranks; rank 0 prints the merged table.");
  p.option("--scenario", "FILE", "any scenario file with trial_regions (default " + scenario_file + ")",
           &scenario_file);
  p.option("--config-dir", "DIR", "component parameter files (default: the installed config/components)", &config_dir);
  p.option("--trials", "N", "number of trials (default 1000)", &trials);
  p.option("--seed", "N", "seed (default 1)", &seed);
  p.option("--operator", "PROFILE", "attentive (default), slow or absent", &profile);
  p.option("--intensity", "X", "disturbance intensity (default: uav_sim.yaml's)", &intensity);
  p.option("--disturbance", "X", "the same as --intensity (the launch scripts' name)", &intensity);
  p.option("--timeout", "SECONDS", "per-trial limit in simulated time (default: the scenario's)", &timeout);
  p.option("--sweep", "X,Y,...", "run once per disturbance intensity, e.g. 0,0.5,1,2,4", &sweep);
  p.option("--threads", "N", "worker threads per process (default 0: every core, shared by the ranks of a host)",
           &threads);
  p.option("--csv", "FILE", "per-trial table", &csv_path);
  p.option("--uavs", "N",
           "a fleet of N UAVs sharing the room in every trial (default 1): each a start and a target of its own,\n"
           "the same crossing direction, each an obstacle of the others' planners; one row per UAV (1-16)",
           &uavs);
  std::vector<std::string> overrides;
  p.option("--param", "COMPONENT.KEY=VALUE",
           "override a component's parameter (repeatable), as the components and launch scripts take it", &overrides);
  bool trace = false, hold = false, plan = false;
  p.flag("--plan",
         "fly the plan of a live run instead of independent random pairs: run_scenario.sh --trials N --seed S's\n"
         "start and targets, flown in order: each trial from where the UAV ended the one before, with the r_s\n"
         "the operator left; a crash or a trial ending blocked or timed out ends the series, as it ends the live run\n"
         "(to compare the two, trial for trial)",
         &plan);
  p.flag("--hold",
         "every trial lasts its whole timeout: after arriving the UAV must hold its goal (a later contact "
         "still counts)",
         &hold);
  p.flag("--trace", "print every warning, r_s change and target of every trial (use --threads 1)", &trace);
  p.parse(argc, argv);
  // The nodes log as the components do; over thousands of trials only warnings are news.
  if (std::getenv("BILATERAL_LOG_LEVEL") == nullptr) bd::set_log_level(bd::LogLevel::Warn);

  int rank = 0, ranks = 1;
#ifdef BILATERAL_WITH_MPI
  // Only under an MPI launcher: a plain start needs no MPI runtime at all.
  const bool mpi = std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK");
  if (mpi) {
    MPI_Init(&argc, &argv);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  }
#endif
  const int rc = app::run_component("monte_carlo", [&] {
    if (trials < 1) throw bilateral::io::ConfigError("--trials", "", "must be at least 1");
    if (uavs < 1 || uavs > 16) throw bilateral::io::ConfigError("--uavs", "", "must be in 1..16");
    if (uavs > 1 && plan)
      throw bilateral::io::ConfigError("--uavs", "", "a fleet flies independent trials, not --plan");
    if (threads < 0 || threads > 1024) throw bilateral::io::ConfigError("--threads", "", "must be in 0..1024");
    if (threads == 0) {
      const int local = env_int("OMPI_COMM_WORLD_LOCAL_SIZE", 1);
      threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()) / std::max(1, local));
    }
    const app::Scenario sc = app::load_scenario(scenario_file);
    if (sc.regions.size() != 2 && !(plan && trials == 1))
      throw bilateral::io::ConfigError(sc.file, "trial_regions", "needed by monte_carlo");
    app::LockstepConfig cfg = app::load_lockstep_config(sc, config_dir, profile, overrides);
    if (timeout != -1 && !(timeout > 0)) throw bilateral::io::ConfigError("--timeout", "", "must be positive");
    if (timeout > 0) cfg.timeout = timeout;
    cfg.run_to_timeout = hold;
    if (!intensity.empty()) cfg.sim.model.disturbance_intensity = app::parse_disturbance(intensity);
    if (trace) cfg.trace = &std::cerr;

    std::vector<double> intensities;
    if (sweep.empty()) {
      intensities.push_back(cfg.sim.model.disturbance_intensity);
    } else {
      std::stringstream ss(sweep);
      std::string item;
      while (std::getline(ss, item, ',')) intensities.push_back(app::parse_disturbance(item));
    }
    std::ofstream csv;
    if (!csv_path.empty() && rank == 0) {
      csv.open(csv_path);
      if (!csv) throw bilateral::io::ConfigError("--csv", "", "cannot write '" + csv_path + "'");
      csv << (uavs > 1 ? "intensity,uav," : "intensity,");
      std::ostringstream header;
      app::write_trials_csv(header, {}, sc.uav_radius);
      std::string h = header.str();
      if (uavs > 1) h = h.substr(0, h.size() - 1) + ",min_separation_m,uav_contact\n";
      csv << h;
    }
    int result = 0;
    for (double x : intensities) {
      cfg.sim.model.disturbance_intensity = x;
      const auto t0 = std::chrono::steady_clock::now();
      std::vector<double> packed =
          run_shard(sc, cfg, trials, static_cast<uint64_t>(seed), rank, ranks, threads, plan, uavs);
#ifdef BILATERAL_WITH_MPI
      if (ranks > 1) {
        std::vector<double> merged(packed.size(), 0.0);
        MPI_Reduce(packed.data(), merged.data(), static_cast<int>(packed.size()), MPI_DOUBLE, MPI_SUM, 0,
                   MPI_COMM_WORLD);
        packed.swap(merged);
      }
#endif
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (rank != 0) continue;
      std::vector<app::TrialVerdict> verdicts;
      int passages = 0;
      for (int k = 0; k < trials * uavs; ++k) {
        const double* f = &packed[static_cast<std::size_t>(k) * kFields];
        if (f[0] != 1.0) throw std::runtime_error("trial " + std::to_string(k / uavs) + " was run by no rank");
        verdicts.push_back(unpack(f));
        passages += app::passed(sc, verdicts.back());
      }
      const app::RunSummary s = app::summarise(verdicts);
      const app::Interval ci = app::wilson_interval(s.collisions, s.trials);
      char extra[512];
      std::snprintf(extra, sizeof extra,
                    ",\"intensity\":%.2f,\"collision_free_trials\":%d,\"collision_rate\":%.4f,"
                    "\"collision_rate_ci95\":[%.4f,%.4f],\"timed_out\":%d,\"passages\":%d,"
                    "\"help_requests_per_trial\":%.2f,\"max_incursion_m\":%.3f,\"operator\":\"%s\","
                    "\"trials_per_s\":%.1f,\"threads\":%d,\"ranks\":%d,\"uavs\":%d",
                    x, s.trials - s.collisions, static_cast<double>(s.collisions) / s.trials, ci.lo, ci.hi, s.timed_out,
                    passages, static_cast<double>(s.help_requests) / s.trials, s.max_incursion, profile.c_str(),
                    s.trials / wall, threads, ranks, uavs);
      std::printf("%s\n", app::summary_json(s, sc.uav_radius, extra).c_str());
      std::fflush(stdout);
      if (csv.is_open()) {
        std::ostringstream rows;
        app::write_trials_csv(rows, verdicts, sc.uav_radius);
        std::string line;
        std::istringstream in(rows.str());
        std::getline(in, line);  // header
        char lead[48];
        for (int row = 0; std::getline(in, line); ++row) {
          if (uavs == 1) {
            std::snprintf(lead, sizeof lead, "%.2f,", x);
            csv << lead << line << "\n";
            continue;
          }
          // A fleet: the trial column counts trials, the uav column names the UAV.
          const auto& v = verdicts[static_cast<std::size_t>(row)];
          std::snprintf(lead, sizeof lead, "%.2f,%d,%d", x, row % uavs + 1, row / uavs + 1);
          char tail[48];
          std::snprintf(tail, sizeof tail, ",%.3f,%d", std::isfinite(v.min_separation) ? v.min_separation : 99.0,
                        v.uav_contact ? 1 : 0);
          csv << lead << line.substr(line.find(',')) << tail << "\n";
        }
      }
      if (!s.success()) result = 1;
    }
    return result;
  });
#ifdef BILATERAL_WITH_MPI
  if (ranks > 1 || mpi) MPI_Finalize();
#endif
  return rc;
}
