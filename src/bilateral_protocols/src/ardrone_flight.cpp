#include "bilateral_protocols/ardrone_flight.hpp"

#include "bilateral_protocols/ardrone.hpp"

namespace bilateral::protocols {
namespace {
// Control states of navdata's demo option (ctrl_state >> 16).
constexpr uint32_t kLanded = 2, kFlying = 3, kHovering = 4, kTakingOff = 6, kGotoFix = 7, kLanding = 8, kLooping = 9;
}  // namespace

bool ArdroneFlight::airborne() const {
  return known_ && (control_state_ == kFlying || control_state_ == kHovering || control_state_ == kTakingOff ||
                    control_state_ == kGotoFix || control_state_ == kLooping || control_state_ == kLanding);
}
bool ArdroneFlight::landed() const { return known_ && !airborne(); }

std::string ArdroneFlight::request(Request r) {
  switch (r) {
    case Request::Takeoff:
      if (in_emergency()) return "the drone is in emergency: reset the emergency first";
      want_flying_ = true;
      return "";
    case Request::Land:
      want_flying_ = false;
      blind_cycles_ = 0;
      return "";
    case Request::Emergency:
      want_flying_ = false;
      blind_cycles_ = 0;
      if (in_emergency()) return "already in emergency";
      held_ = Held::Emergency;  // with the state unknown, the edge is safe either way (a reset lands)
      held_cycles_ = 0;
      return "";
    case Request::ResetEmergency:
      if (!known_) return "no navdata: the emergency state is unknown, a reset edge could cut the motors";
      if (!emergency_) return "not in emergency: a reset edge would cut the motors";
      want_flying_ = false;
      held_ = Held::Reset;
      held_cycles_ = 0;
      return "";
  }
  return "unknown request";
}

void ArdroneFlight::on_navdata(uint32_t state_bits, uint32_t control_state, bool restarted) {
  const bool was_blind = blind_cycles_ > 0;
  known_ = true;
  blind_cycles_ = 0;
  emergency_ = (state_bits & kNavStateEmergency) != 0;
  command_ack_ = (state_bits & kNavStateCommandAck) != 0;
  control_state_ = control_state;
  // Navdata back within the blind hover: the flight goes on only if the drone is still in the
  // air (one that is on the ground again, e.g. after a battery swap, must not take off unasked).
  if (was_blind && (!airborne() || control_state_ == kTakingOff || restarted)) want_flying_ = false;
  // The held edge is confirmed by the change it asked for.
  if ((held_ == Held::Emergency && emergency_) || (held_ == Held::Reset && !emergency_)) held_ = Held::None;
  if (emergency_) want_flying_ = false;  // motors are off: a take-off needs a reset and a new request
}

void ArdroneFlight::on_connection_lost() {
  // Never connected: nothing was lost, and a take-off asked for at start waits for the drone.
  if (!known_) return;
  const bool was_flying = want_flying_ && airborne();
  known_ = false;
  command_ack_ = false;
  if (was_flying) {
    blind_cycles_ = kBlindHoverCycles;  // hover, then land unless navdata returns
  } else {
    want_flying_ = false;
  }
}

ArdroneFlight::Cycle ArdroneFlight::cycle(uint32_t& seq) {
  Cycle c;
  if (command_ack_) c.commands += "AT*CTRL=" + std::to_string(++seq) + ",5,0\r";
  if (held_ != Held::None && ++held_cycles_ > kConfirmCycles) {
    c.unconfirmed = held_ == Held::Emergency ? "emergency" : "reset";
    held_ = Held::None;
  }
  if (held_ != Held::None) {
    c.commands += at_ref(++seq, kRefEmergency);  // held until navdata shows the change
    return c;
  }
  if (blind_cycles_ > 0 && --blind_cycles_ == 0) {
    want_flying_ = false;
    c.failsafe_landing = true;
  }
  if (want_flying_ && landed()) {
    if (++takeoff_cycles_ > kTakeoffCycles) {  // the drone does not lift off: give the take-off up
      want_flying_ = false;
      c.unconfirmed = "takeoff";
    }
  } else {
    takeoff_cycles_ = 0;
  }
  const bool hold_level = want_flying_ && (known_ || blind_cycles_ > 0);
  if (want_flying_ && landed()) c.commands += "AT*FTRIM=" + std::to_string(++seq) + ",\r";
  c.commands += at_ref(++seq, hold_level ? kRefTakeoff : kRefBase);
  c.pcmd_allowed = want_flying_ && airborne() && !in_emergency();
  return c;
}

}  // namespace bilateral::protocols
