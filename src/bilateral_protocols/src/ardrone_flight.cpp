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
      if (!want_flying_) trim_pending_ = true;
      want_flying_ = true;
      return "";
    case Request::Land:
      want_flying_ = false;
      trim_pending_ = false;
      return "";
    case Request::Emergency:
      want_flying_ = false;
      trim_pending_ = false;
      if (in_emergency()) return "already in emergency";
      edge_pending_ = true;  // with the state unknown, the edge is safe either way (a reset lands)
      return "";
    case Request::ResetEmergency:
      if (!known_) return "no navdata: the emergency state is unknown, a reset edge could cut the motors";
      if (!emergency_) return "not in emergency: a reset edge would cut the motors";
      want_flying_ = false;
      edge_pending_ = true;
      return "";
  }
  return "unknown request";
}

void ArdroneFlight::on_navdata(uint32_t state_bits, uint32_t control_state) {
  known_ = true;
  emergency_ = (state_bits & kNavStateEmergency) != 0;
  command_ack_ = (state_bits & kNavStateCommandAck) != 0;
  control_state_ = control_state;
  if (emergency_) {
    want_flying_ = false;  // motors are off: a take-off needs a reset and a new request
    trim_pending_ = false;
  }
}

void ArdroneFlight::on_connection_lost() {
  // Never connected: nothing was lost, and a take-off asked for at start waits for the drone.
  if (!known_) return;
  known_ = false;
  want_flying_ = false;
  trim_pending_ = false;
  edge_pending_ = false;
  command_ack_ = false;
}

ArdroneFlight::Cycle ArdroneFlight::cycle(uint32_t& seq) {
  Cycle c;
  if (command_ack_) c.commands += "AT*CTRL=" + std::to_string(++seq) + ",5,0\r";
  if (edge_pending_) {
    edge_pending_ = false;
    c.commands += at_ref(++seq, kRefEmergency);
    return c;  // the next cycle sends bit 8 clear again, so a later edge is possible
  }
  if (want_flying_ && trim_pending_ && landed()) {
    trim_pending_ = false;
    c.commands += "AT*FTRIM=" + std::to_string(++seq) + ",\r";
  }
  c.commands += at_ref(++seq, want_flying_ && known_ ? kRefTakeoff : kRefBase);
  c.pcmd_allowed = want_flying_ && airborne() && !in_emergency();
  return c;
}

}  // namespace bilateral::protocols
