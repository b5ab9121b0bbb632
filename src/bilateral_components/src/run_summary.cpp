#include "bilateral_app/run_summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace bilateral::app {

RunSummary summarise(const std::vector<TrialVerdict>& verdicts) {
  RunSummary s;
  double min_clear = std::numeric_limits<double>::infinity();
  double min_sep = std::numeric_limits<double>::infinity();
  for (const auto& v : verdicts) {
    ++s.trials;
    switch (v.outcome) {
      case Outcome::Reached:
        ++s.reached;
        s.time_sum += v.time_to_goal();
        break;
      case Outcome::Redefined:
        ++s.redefined;
        break;
      case Outcome::Blocked:
        ++s.blocked;
        break;
      case Outcome::Collided:
        ++s.collisions;
        break;
      case Outcome::TimedOut:
        ++s.timed_out;
        break;
      case Outcome::Interrupted:
        ++s.interrupted;
        break;
      case Outcome::NotRun:
        ++s.not_run;
        break;
    }
    s.as_expected += v.as_expected();
    s.help_requests += v.help_requests;
    s.interventions += v.interventions;
    min_clear = std::min(min_clear, v.min_clearance);
    min_sep = std::min(min_sep, v.min_separation);
    s.uav_contacts += v.uav_contact && v.collided();
    s.max_incursion = std::max(s.max_incursion, v.max_incursion);
    const std::string o = to_string(v.outcome), e = to_string(v.expected);
    s.outcome = s.trials == 1 ? o : (s.outcome == o ? o : "mixed");
    s.expected = s.trials == 1 ? e : (s.expected == e ? e : "mixed");
  }
  s.min_clearance = std::isfinite(min_clear) ? min_clear : -1.0;
  s.fleet = std::isfinite(min_sep);
  s.min_separation = s.fleet ? min_sep : 0.0;
  return s;
}

std::string summary_json(const RunSummary& s, double uav_radius, const std::string& extra) {
  char buf[768];
  std::snprintf(buf, sizeof buf,
                "{\"trials\":%d,\"reached\":%d,\"collisions\":%d,\"min_clearance_m\":%.3f,\"uav_radius_m\":%.2f,"
                "\"help_requests\":%d,\"operator_interventions\":%d,\"mean_time_to_target_s\":%.2f,"
                "\"redefined\":%d,\"blocked\":%d,\"min_gap_m\":%.3f,\"outcome\":\"%s\",\"expected\":\"%s\","
                "\"as_expected\":%d",
                s.trials, s.reached, s.collisions, s.min_clearance, uav_radius, s.help_requests, s.interventions,
                s.reached ? s.time_sum / s.reached : 0.0, s.redefined, s.blocked,
                s.min_clearance >= 0 ? s.min_clearance - uav_radius : -1.0, s.outcome.c_str(), s.expected.c_str(),
                s.as_expected);
  std::string fleet;  // only where another UAV was seen: a single UAV's line is as it always was
  if (s.fleet) {
    char f[96];
    std::snprintf(f, sizeof f, ",\"uav_contacts\":%d,\"min_separation_m\":%.3f", s.uav_contacts, s.min_separation);
    fleet = f;
  }
  return std::string(buf) + fleet + extra + "}";
}

void write_trials_csv(std::ostream& out, const std::vector<TrialVerdict>& verdicts, double uav_radius) {
  out << "trial,start_x,start_y,target_x,target_y,goal_x,goal_y,end_x,end_y,outcome,expected,time_s,help_requests,"
         "operator_interventions,collided,impact_speed_m_s,min_clearance_m,min_gap_m,max_incursion_m\n";
  for (std::size_t k = 0; k < verdicts.size(); ++k) {
    const auto& v = verdicts[k];
    const bool ran = v.outcome != Outcome::NotRun;
    char row[400];
    std::snprintf(
        row, sizeof row, "%zu,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%s,%s,%.2f,%d,%d,%d,%.2f,%.3f,%.3f,%.3f\n", k + 1,
        v.start.x(), v.start.y(), v.target.x(), v.target.y(), v.goal.x(), v.goal.y(), v.end.x(), v.end.y(),
        to_string(v.outcome), to_string(v.expected), ran ? v.time_to_goal() : -1.0, v.help_requests, v.interventions,
        v.collided() ? 1 : 0, v.impact_speed, std::isfinite(v.min_clearance) ? v.min_clearance : -1.0,
        std::isfinite(v.min_clearance) ? v.min_clearance - uav_radius : -1.0, v.max_incursion);
    out << row;
  }
}

Interval wilson_interval(int k, int n, double z) {
  if (n <= 0) return {0.0, 1.0};
  const double p = static_cast<double>(k) / n, z2 = z * z;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n)) / (1.0 + z2 / n);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

}  // namespace bilateral::app
