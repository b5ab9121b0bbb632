#include "bilateral_drivers/ardrone_link_node.hpp"

#include <stdexcept>
#include <utility>

#include "bilateral_app/convert.hpp"
#include "bilateral_dds/log.hpp"
#include "bilateral_protocols/ardrone.hpp"

namespace bilateral::drivers {

namespace pr = protocols;
namespace WC = bilateral_msgs::msg::Warning_Constants;
namespace FC = bilateral_msgs::msg::FlightCommand_Constants;
using pr::DeviceFault;

namespace {
const ArdroneLinkNode::Config& checked(const ArdroneLinkNode::Config& c) {
  if (!(c.cmd_timeout_s > 0)) throw std::invalid_argument("the cmd_vel timeout must be positive");
  if (!(c.nav_timeout_s > 0)) throw std::invalid_argument("the navdata timeout must be positive");
  return c;
}
}  // namespace

ArdroneLinkNode::ArdroneLinkNode(const Config& cfg, Outputs out, nodes::Stamper stamp)
    : cfg_(checked(cfg)), out_(std::move(out)), stamp_(std::move(stamp)), nav_watch_(cfg.nav_timeout_s, 0) {
  if (cfg_.takeoff) flight_.request(pr::ArdroneFlight::Request::Takeoff);
}

void ArdroneLinkNode::start(double t) {
  out_.navdata_trigger();
  send_demo_config();
  out_.at(pr::at_ref(++seq_, pr::kRefBase));
  last_trigger_ = last_wdg_ = t;
  nav_watch_ = core::StreamWatchdog(cfg_.nav_timeout_s, t);  // armed: a drone that never answers is lost too
}

void ArdroneLinkNode::send_demo_config() { out_.at(pr::at_config(++seq_, "general:navdata_demo", "TRUE")); }

void ArdroneLinkNode::on_cmd_vel(const geometry_msgs::msg::Twist& cmd, double t) {
  cmd_ = cmd;
  cmd_t_ = t;
}

void ArdroneLinkNode::on_flight_command(const bilateral_msgs::msg::FlightCommand& c, double /*t*/) {
  const std::string who = c.source().empty() ? "an unnamed source" : c.source();
  using R = pr::ArdroneFlight::Request;
  std::string why;
  switch (c.command()) {
    case FC::TAKEOFF:
      why = flight_.request(R::Takeoff);
      if (why.empty()) LOG_INFO("take-off requested by " << who);
      break;
    case FC::LAND:
      why = flight_.request(R::Land);
      if (why.empty()) LOG_INFO("land requested by " << who);
      break;
    case FC::EMERGENCY:
      why = flight_.request(R::Emergency);
      if (why.empty()) LOG_WARN("EMERGENCY (motors off) requested by " << who);
      break;
    case FC::RESET_EMERGENCY:
      why = flight_.request(R::ResetEmergency);
      if (why.empty()) LOG_INFO("emergency reset requested by " << who);
      break;
    default:
      why = "unknown flight command " + std::to_string(int(c.command())) + " (1..4 expected)";
  }
  if (why.empty()) return;
  ++refused_;
  LOG_WARN("refused flight command " << int(c.command()) << " from " << who << ": " << why);
  out_.warning(app::make_warning(WC::UNSAFE_VALUE_REFUSED, WC::SEVERITY_WARNING, true, {0, 0}, "ardrone_driver",
                                 "refused flight command from " + who + ": " + why));
}

void ArdroneLinkNode::cycle(double t) {
  const bool held_before = flight_.edge_held();
  const pr::ArdroneFlight::Cycle c = flight_.cycle(seq_);
  out_.at(c.commands);
  if (!c.unconfirmed.empty()) {
    // One fault kind for three commands: another command's open episode is closed first, so
    // each unconfirmed command is an episode of its own and always announced.
    if (!open_unconfirmed_.empty() && open_unconfirmed_ != c.unconfirmed)
      out_.faults.cleared(DeviceFault::CommandUnconfirmed, "superseded: " + c.unconfirmed + " unconfirmed");
    open_unconfirmed_ = c.unconfirmed;
    if (c.unconfirmed == "takeoff") {
      LOG_ERROR("take-off not confirmed by navdata within 5 s: given up");
      out_.faults.fault(DeviceFault::CommandUnconfirmed, t,
                        "TAKE-OFF (flat trim and REF bit 9) sent for 5 s but navdata still shows the drone on the "
                        "ground: given up (battery? request it again)",
                        1);
    } else {
      const std::string what = c.unconfirmed == "emergency" ? "EMERGENCY (motors off)" : "emergency RESET";
      LOG_ERROR(what << " not confirmed by navdata within 1 s: given up");
      out_.faults.fault(DeviceFault::CommandUnconfirmed, t,
                        what + " sent for 1 s but navdata never showed it: check the drone", 1);
    }
  } else if (held_before && !flight_.edge_held()) {
    out_.faults.cleared(DeviceFault::CommandUnconfirmed, "the AR.Drone confirmed the command");
    open_unconfirmed_.clear();
  }
  if (c.failsafe_landing) {
    LOG_ERROR("navdata still lost after hovering blind: landing");
    out_.faults.fault(DeviceFault::FailsafeAction, t,
                      "failsafe landing: no navdata from the AR.Drone at " + cfg_.host + " after hovering blind", 1);
  }
  const bool fresh = c.pcmd_allowed && t - cmd_t_ <= cfg_.cmd_timeout_s;
  out_.at(fresh ? pr::at_pcmd(++seq_, cmd_.linear().x(), cmd_.linear().y(), cmd_.linear().z(), cmd_.angular().z())
                : pr::at_pcmd(++seq_, 0, 0, 0, 0));  // stale cmd_vel or not meant to fly: hover
  if (t - last_wdg_ >= 1.0) {                        // reset the drone's communication watchdog
    last_wdg_ = t;
    out_.at(pr::at_comwdg(++seq_));
  }
}

void ArdroneLinkNode::on_navdata(const uint8_t* data, std::size_t size, double t) {
  std::string why;
  const auto d = pr::parse_navdata(data, size, &why);
  if (!d || !d->has_demo) {
    ++nav_errors_;
    const std::string reason = d ? std::string("no demo option") : why;
    if (out_.faults.fault(DeviceFault::MalformedData, t, "malformed navdata dropped: " + reason, 1))
      LOG_WARN("dropped navdata (" << reason << "); " << nav_errors_ << " so far");
    return;
  }
  // After a loss: a sequence below the last one seen means the drone rebooted.
  const bool restarted = seq_before_loss_ > 0 && d->sequence < seq_before_loss_;
  seq_before_loss_ = 0;
  if (nav_order_.check(d->sequence) == pr::SequenceFilter::Verdict::Stale) {
    if (nav_order_.stale() <= 10 || nav_order_.stale() % 100 == 0)
      LOG_WARN("dropped out-of-order navdata " << d->sequence << " (after " << nav_order_.last() << "); "
                                               << nav_order_.stale() << " so far");
    return;
  }
  if (nav_watch_.feed(t) == core::StreamWatchdog::Edge::Back)
    out_.faults.cleared(DeviceFault::NoData, "navdata from the AR.Drone again");
  const bool was_emergency = flight_.in_emergency();
  const bool was_held = flight_.edge_held();
  flight_.on_navdata(d->state, d->ctrl_state >> 16, restarted);
  if (restarted) LOG_WARN("navdata sequence restarted at " << d->sequence << ": the drone rebooted");
  if (was_held && !flight_.edge_held()) {
    out_.faults.cleared(DeviceFault::CommandUnconfirmed, "the AR.Drone confirmed the command");
    open_unconfirmed_.clear();
  }
  const uint32_t cs = d->ctrl_state >> 16;
  if (open_unconfirmed_ == "takeoff" && (cs == 3 || cs == 4 || cs == 6)) {  // flying, hovering, taking off
    open_unconfirmed_.clear();
    out_.faults.cleared(DeviceFault::CommandUnconfirmed, "the AR.Drone took off");
  }
  if (flight_.in_emergency() && !was_emergency)
    out_.faults.fault(DeviceFault::DeviceEmergency, t, "the AR.Drone reports emergency (motors off)", 1);
  else if (!flight_.in_emergency() && was_emergency)
    out_.faults.cleared(DeviceFault::DeviceEmergency, "the AR.Drone's emergency is cleared");
  bilateral_msgs::msg::DroneStatus s;
  s.header().stamp(stamp_(t));
  s.header().frame_id("base_link");
  s.state(static_cast<uint8_t>(d->ctrl_state >> 16));
  s.connected(true);
  s.emergency((d->state & pr::kNavStateEmergency) != 0);
  s.battery_percent(static_cast<float>(d->battery_percent));
  s.roll_deg(d->phi_mdeg / 1000.0f);
  s.pitch_deg(d->theta_mdeg / 1000.0f);
  s.yaw_deg(d->psi_mdeg / 1000.0f);
  s.altitude_m(d->altitude_mm / 1000.0f);
  s.vx_m_s(d->vx_mm_s / 1000.0f);
  s.vy_m_s(d->vy_mm_s / 1000.0f);
  s.navdata_sequence(d->sequence);
  s.navdata_errors(nav_errors_);
  out_.status(s);
}

void ArdroneLinkNode::check(double t) {
  if (nav_watch_.fresh(t)) return;
  if (nav_watch_.check(t) == core::StreamWatchdog::Edge::Lost) {
    seq_before_loss_ = static_cast<uint32_t>(nav_order_.last());  // to tell a reboot from a gap
    nav_order_.forget();                                          // it may come back counting from anywhere
    flight_.on_connection_lost();  // in flight: hover blind, then land; else no take-off without a new request
    LOG_WARN("no navdata from " << cfg_.host << " for " << cfg_.nav_timeout_s << " s");
    out_.faults.fault(DeviceFault::NoData, t,
                      "no navdata from the AR.Drone at " + cfg_.host +
                          (flight_.blind_hover() ? ": hovering, landing in 2 s unless navdata returns" : ""),
                      1);
  }
  if (t - last_trigger_ > 1.0) {  // ask again: the drone may have rebooted
    last_trigger_ = t;
    out_.navdata_trigger();
    send_demo_config();
  }
}

void ArdroneLinkNode::land_on_exit() {
  for (int k = 0; k < 10; ++k) out_.at(pr::at_ref(++seq_, pr::kRefBase));
}

std::string ArdroneLinkNode::stats_json() const {
  return "{\"malformed\":" + std::to_string(nav_errors_) + ",\"out_of_order\":" + std::to_string(nav_order_.stale()) +
         ",\"refused_commands\":" + std::to_string(refused_) + "}";
}

}  // namespace bilateral::drivers
