#include "bilateral_nodes/lockstep_bus.hpp"

namespace bilateral::nodes {

void LockstepBus::every(double period, double phase, std::function<void(double)> tick) {
  periodics_.push_back(std::make_unique<Periodic>(Periodic{period, phase, std::move(tick)}));
  schedule_tick(periodics_.back().get(), 0);
}

// Each tick schedules the next at an exact multiple of the period (no drift).
void LockstepBus::schedule_tick(Periodic* p, int64_t k) {
  schedule(p->phase + p->period * static_cast<double>(k), [this, p, k](double t) {
    p->tick(t);
    schedule_tick(p, k + 1);
  });
}

void LockstepBus::run_until(double t_end, const std::function<bool()>& stop) {
  while (!queue_.empty()) {
    Event e = queue_.top();
    if (e.t > t_end) break;
    queue_.pop();
    now_ = e.t;
    ++events_;
    e.run(e.t);
    if (stop && stop()) break;
  }
}

}  // namespace bilateral::nodes
