#include "bilateral_core/setpoint_selector.hpp"

#include <cmath>

#include "bilateral_core/errors.hpp"

namespace bilateral::core {

void SetpointSelectorParams::validate() const {
  namespace d = selector_decl;
  require(d::r_max, r_max);
  require(d::target_tolerance, target_tolerance);
  require(d::blocked_time, blocked_time);
  require(d::progress_epsilon, progress_epsilon);
  require(d::help_repeat_period, help_repeat_period);
  require(d::help_clear_distance, help_clear_distance);
  require(d::relocation_margin, relocation_margin);
  require(d::max_relocations, max_relocations);
}

SetpointSelector::SetpointSelector(const ObstacleMap& map, SetpointSelectorParams params, double r_s, RsLimits limits)
    : map_(&map), p_(params), limits_(limits), r_s_(r_s) {
  p_.validate();
  require(experiment_decl::r_i, limits_.r_i);
  if (!(limits_.r_o > limits_.r_i)) throw ParameterError("r_o", "must be greater than r_i");
  const std::string why = limits_.violation(r_s);
  if (!why.empty()) throw ParameterError("r_s", why);
}

void SetpointSelector::set_path(std::vector<Vec2> path, double t) {
  path_ = std::move(path);
  hold_.reset();
  remaining_.assign(path_.size(), 0.0);
  for (std::size_t k = path_.size(); k-- > 1;) remaining_[k - 1] = remaining_[k] + (path_[k] - path_[k - 1]).norm();
  reached_ = false;
  // A new path (a new target, or a re-plan as r_s is lowered) keeps a help request in force:
  // only progress along it withdraws it (or no path at all).
  if (blocked_ && path_.empty()) {
    events_.push_back({SelectorEventType::HelpCleared, t, Vec2(0, 0), 0});
    blocked_ = false;
  }
  if (blocked_) constriction_remaining_ = std::numeric_limits<double>::infinity();  // found anew on this path
  reset_progress(t);
}

bool SetpointSelector::set_r_s(double r_s, double t) {
  (void)t;  // progress is judged by the motion it allows, not by the change itself
  const std::string why = limits_.violation(r_s);
  if (!why.empty()) {
    last_refusal_ = why;
    return false;
  }
  r_s_ = r_s;
  return true;
}

void SetpointSelector::reset_progress(double t) {
  best_remaining_ = std::numeric_limits<double>::infinity();
  last_progress_t_ = t;
}

std::pair<Vec2, int> SetpointSelector::relocate(const Vec2& x_c) const {
  // Fig. 6: push x_c out along the normal from the nearest obstacle point onto the r_s border.
  // A second step handles a second obstacle within r_s (double relocation, e.g. a corner).
  Vec2 x = x_c;
  int steps = 0;
  for (int k = 0; k < p_.max_relocations; ++k) {
    const auto [q, idx] = map_->nearest_obstacle(x);
    Vec2 away = x - q;
    const double d = away.norm();
    if (d >= r_s_) break;
    if (d < 1e-9) {
      // On the obstacle itself: leave along the segment's normal, towards the previous x.
      if (idx >= 0) {
        const Segment& s = map_->segments()[idx];
        const Vec2 t = (s.b - s.a).normalized();
        away = Vec2(-t.y(), t.x());
        if (away.dot(x_c - q) < 0) away = -away;
      } else {
        away = Vec2(1, 0);
      }
    } else {
      away /= d;
    }
    x = q + away * (r_s_ + p_.relocation_margin);
    ++steps;
  }
  // In a space narrower than 2 r_s no point is r_s from every wall: the pushes only move x_c
  // from one wall towards the opposite one. Then x_c goes to the point of most clearance near
  // it instead (the middle of a corridor or a door), never closer to a wall than it was.
  if (steps > 0 && map_->d_obs(x) < r_s_) {
    const Vec2 climbed = most_clearance_near(x_c, r_s_);
    if (map_->d_obs(climbed) >= map_->d_obs(x)) x = climbed;  // never worse than the pushes
  }
  return {x, steps};
}

Vec2 SetpointSelector::most_clearance_near(const Vec2& from, double reach) const {
  // Hill climbing on d_obs: away from the nearest obstacle point, or, where a second obstacle is
  // about as near (a corner, the end of a corridor), along the bisector of the two; a step that
  // does not gain is halved, down to 1 mm. No step is longer than the clearance where it starts
  // (d_obs is 1-Lipschitz: it cannot cross a wall), none leaves the map or `reach` from `from`,
  // and the climb is bounded (200 steps).
  Vec2 x = from;
  double d = map_->d_obs(x);
  double step = 0.5 * reach;
  for (int k = 0; k < 200 && step > 1e-3; ++k) {
    const auto [q, idx] = map_->nearest_obstacle(x);
    Vec2 away = x - q;
    if (away.norm() < 1e-9) break;
    away.normalize();
    if (idx >= 0) {
      const auto [q2, idx2] = map_->nearest_obstacle(x, idx);
      const Vec2 away2 = x - q2;
      if (idx2 >= 0 && away2.norm() > 1e-9 && away2.norm() < d + step) {
        const Vec2 both = away + away2.normalized();
        if (both.norm() > 1e-6) away = both.normalized();
      }
    }
    const Vec2 next = x + away * std::min(step, std::max(d, 1e-3));
    const double dn = map_->d_obs(next);
    if (dn > d + 1e-6 && (next - from).norm() <= reach && map_->bounds().contains(next)) {
      x = next;
      d = dn;
    } else {
      step *= 0.5;
    }
  }
  return x;
}

std::optional<std::size_t> SetpointSelector::line_of_sight(const Vec2& x_c) const {
  // Algorithm 1: from the end of the path backwards, the first x_{p,i} whose segment from
  // x_c keeps d_obs > r_s.
  for (std::size_t i = path_.size(); i-- > 0;) {
    if (map_->d_obs(x_c, path_[i]) > r_s_) return i;
  }
  return std::nullopt;
}

Vec2 SetpointSelector::limit_r_max(const Vec2& x_c, const Vec2& x_p, double r_max, bool* limited) {
  const Vec2 d = x_p - x_c;
  const double len = d.norm();
  if (limited) *limited = len > r_max;
  if (len <= r_max) return x_p;
  return x_c + d * (r_max / len);  // the point of x_c -> x_p at distance R_max from x_c
}

SetpointOutput SetpointSelector::update(const Vec2& x_c, double t) {
  SetpointOutput out;
  out.x_c_measured = x_c;
  out.r_s = r_s_;
  out.d_obs = map_->d_obs(x_c);
  out.breach = out.d_obs < r_s_;
  if (out.breach != breach_) {
    events_.push_back({out.breach ? SelectorEventType::BreachStarted : SelectorEventType::BreachEnded, t, x_c, 0});
    breach_ = out.breach;
  }
  const auto [x_rel, steps] = out.breach ? relocate(x_c) : std::make_pair(x_c, 0);
  out.x_c = x_rel;
  out.relocated = steps >= 1;
  out.double_relocated = steps >= 2;
  if (path_.empty()) {
    out.hover = true;
    if (!hold_) hold_ = out.x_c;
    out.x_p = out.x_sp = *hold_;
    return out;
  }
  // Target reached: hold the target, where the way to it keeps r_i from every obstacle; else
  // hold where x_c is (relocated out of the r_s band). Within the target tolerance the UAV has
  // arrived; the last centimetres to the exact goal are not worth a contact: in a fleet another
  // UAV may have stopped beside that goal (its disc is in the map) after this one arrived.
  if ((x_c - path_.back()).norm() < p_.target_tolerance) {
    out.target_reached = true;
    out.path_index = path_.size() - 1;
    out.x_p = map_->d_obs(out.x_c, path_.back()) > limits_.r_i ? path_.back() : out.x_c;
    out.x_sp = limit_r_max(out.x_c, out.x_p, p_.r_max, &out.r_max_limited);
    if (!reached_) {
      reached_ = true;
      events_.push_back({SelectorEventType::TargetReached, t, x_c, 0});
      if (blocked_) events_.push_back({SelectorEventType::HelpCleared, t, x_c, 0});
      blocked_ = false;
    }
    return out;
  }
  const auto idx = line_of_sight(out.x_c);
  if (idx) {
    out.path_index = *idx;
    out.x_p = path_[*idx];
  } else {
    // Nothing visible with clearance r_s: hold the relocated position.
    out.path_index = 0;
    out.x_p = out.x_c;
  }
  out.x_sp = limit_r_max(out.x_c, out.x_p, p_.r_max, &out.r_max_limited);

  // No-progress detection on the remaining distance |x_c - x_p| + path length after x_p.
  const double remaining = (x_c - out.x_p).norm() + remaining_[out.path_index];
  if (blocked_ && constriction_remaining_ == std::numeric_limits<double>::infinity())
    constriction_remaining_ = constriction_ahead(out.path_index);  // a new path while blocked
  if (remaining < best_remaining_ - p_.progress_epsilon || best_remaining_ == std::numeric_limits<double>::infinity()) {
    best_remaining_ = remaining;
    last_progress_t_ = t;
    // Hysteresis: withdrawn only once the UAV is through the constriction that stopped it (not
    // by drift, nor by creeping closer to it while r_s is lowered step by step).
    if (blocked_ && remaining < constriction_remaining_ - p_.help_clear_distance) {
      blocked_ = false;
      events_.push_back({SelectorEventType::HelpCleared, t, x_c, 0});
    }
  } else if (!blocked_ && !reached_ && t - last_progress_t_ >= p_.blocked_time) {
    // (Holding a reached target is no lack of progress: drifting out of the tolerance and back
    // asks for nothing.)
    blocked_ = true;
    constriction_remaining_ = constriction_ahead(out.path_index);
    help_count_ = 0;
    last_help_t_ = t;
    events_.push_back({SelectorEventType::HelpRequested, t, x_c, help_count_});
  } else if (blocked_ && t - last_help_t_ >= p_.help_repeat_period) {
    last_help_t_ = t;
    events_.push_back({SelectorEventType::HelpRequested, t, x_c, ++help_count_});
  }
  out.blocked = blocked_;
  return out;
}

double SetpointSelector::constriction_ahead(std::size_t from) const {
  // The first path point ahead closer to an obstacle than r_s, then on to the narrowest point
  // of that stretch (where d_obs stops falling): the passage the UAV waits in front of.
  std::size_t k = from;
  while (k + 1 < path_.size() && map_->d_obs(path_[k]) >= r_s_) ++k;
  while (k + 1 < path_.size() && map_->d_obs(path_[k + 1]) <= map_->d_obs(path_[k])) ++k;
  return remaining_.empty() ? 0.0 : remaining_[std::min(k, remaining_.size() - 1)];
}

std::vector<SelectorEvent> SetpointSelector::take_events() {
  std::vector<SelectorEvent> e;
  e.swap(events_);
  return e;
}

}  // namespace bilateral::core
