// The summary of a run's trial verdicts: the JSON line every runner prints (mission_monitor,
// the launch scripts, monte_carlo), its per-trial CSV, and its success rule. One definition, so
// the live system and the Monte Carlo statistics mean the same by each key (docs/components.md).
#pragma once
#include <ostream>
#include <string>
#include <vector>

#include "bilateral_app/trial_referee.hpp"

namespace bilateral::app {

struct RunSummary {
  int trials = 0;
  int reached = 0, redefined = 0, blocked = 0, timed_out = 0, interrupted = 0, not_run = 0;
  int collisions = 0;   // trials that ended in a contact (each contact is a crash)
  int as_expected = 0;  // trials that ended as they should
  int help_requests = 0, interventions = 0;
  double min_clearance = -1;  // closest centre distance to an obstacle over every trial (-1: no state)
  double max_incursion = 0;
  int uav_contacts = 0;       // a fleet: trials that ended touching another UAV (among collisions)
  bool fleet = false;         // another UAV was seen (the two keys below are reported)
  double min_separation = 0;  // a fleet: least gap to another UAV's disc over every trial
  double time_sum = 0;        // over reached trials
  std::string outcome;        // the outcome shared by every trial, or "mixed"
  std::string expected;       // likewise for the expectations
  /// Every trial ended as expected and none touched an obstacle.
  bool success() const { return trials > 0 && as_expected == trials && collisions == 0; }
};

RunSummary summarise(const std::vector<TrialVerdict>& verdicts);
/// {"trials":..,"reached":..,"collisions":..,"min_clearance_m":..,"uav_radius_m":..,
///  "help_requests":..,"operator_interventions":..,"mean_time_to_target_s":..,"redefined":..,
///  "blocked":..,"min_gap_m":..,"outcome":"..","expected":"..","as_expected":..} and, where
///  another UAV of a fleet was seen, "uav_contacts":..,"min_separation_m":.. (disc to disc).
/// `extra` (already formatted `,"key":value` pairs) is appended before the closing brace.
std::string summary_json(const RunSummary& s, double uav_radius, const std::string& extra = "");
void write_trials_csv(std::ostream& out, const std::vector<TrialVerdict>& verdicts, double uav_radius);

/// Wilson score interval of a binomial proportion k / n at 95 % (z = 1.96): [lo, hi].
struct Interval {
  double lo, hi;
};
Interval wilson_interval(int k, int n, double z = 1.959963984540054);

}  // namespace bilateral::app
