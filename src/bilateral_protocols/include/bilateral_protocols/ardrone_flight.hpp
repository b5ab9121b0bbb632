// The AR.Drone's flight state as the driver must track it, driven by navdata (no sockets, no
// clock): what each 30 ms cycle sends, given the requests (/uav/flight_command) and the drone's
// own state bits. The rules, from the AR.Drone SDK 2.0 developer guide and its ardrone_api.h:
//  - AT*REF is sent every cycle: take-off bit 9 while the drone is meant to fly, else the base.
//  - The emergency bit 8 acts on its rising edge and toggles the drone's emergency, and only
//    where it applies (EMERGENCY on a drone not in emergency; RESET only on one whose navdata
//    emergency flag, bit 31, is set: the same edge on a drone flying normally would cut its
//    motors). UDP over the drone's Wi-Fi loses datagrams, so the bit is HELD in every cycle's
//    REF until navdata shows the change (the drone sees its rising edge in the first REF that
//    arrives), as node-ar-drone's Client.js holds it for disableEmergency; then it drops. A
//    change not seen within kConfirmCycles (about 1 s) is given up and reported (unconfirmed).
//  - AT*FTRIM (flat trim) travels in the same datagram as every take-off REF sent while navdata
//    still shows the drone on the ground, so no take-off can arrive without its trim (a lost
//    datagram loses both). Take-off in emergency is refused. A take-off whose navdata still
//    shows the drone on the ground after kTakeoffCycles (about 5 s: a low battery, a drone
//    that refuses) is given up and reported (unconfirmed "takeoff"): the level is dropped, so a
//    drone picked up and put down later cannot take off unasked.
//  - navdata's command-ACK bit 6 set (a CONFIG was received) is answered by AT*CTRL=seq,5,0.
//  - Navdata lost in flight (on_connection_lost while meant to fly): the drone is not known to
//    be in emergency or on the ground, and AT commands may still reach it. Policy, for safety:
//    hover in place (take-off level held, PCMD hover) for kBlindHoverCycles (about 2 s) so a
//    Wi-Fi gap does not end the flight, then land (failsafe_landing()); navdata back before
//    then resumes the flight, unless the drone comes back on the ground, taking off, or with
//    its navdata sequence counting from below (it rebooted): then it is told to land. A drone
//    that rebooted within the 2 s would receive the take-off level: an AR.Drone 2.0 cannot (it
//    must boot and bring its Wi-Fi access point back, and the client rejoin it, first). Landed
//    or never connected: nothing to hold.
//  - A drone whose navdata returns after that landing (e.g. a battery swap) is not assumed
//    flying: take-off needs a new request.
#pragma once
#include <cstdint>
#include <string>

namespace bilateral::protocols {

inline constexpr uint32_t kNavStateFlying = 1u << 0;
inline constexpr uint32_t kNavStateCommandAck = 1u << 6;
inline constexpr uint32_t kNavStateEmergency = 1u << 31;

class ArdroneFlight {
 public:
  enum class Request { Takeoff, Land, Emergency, ResetEmergency };
  static constexpr int kConfirmCycles = 34;     // ~1 s of 30 ms cycles to see EMERGENCY / RESET in navdata
  static constexpr int kBlindHoverCycles = 67;  // ~2 s hovering after navdata loss in flight, then land
  static constexpr int kTakeoffCycles = 167;    // ~5 s of take-off level with navdata showing the ground
  /// Applies a request; returns "" when accepted, else why it is refused (for the warning).
  std::string request(Request r);
  /// Every valid navdata datagram: the drone state bits and the control state (the demo
  /// option's ctrl_state >> 16: 2 landed, 3 flying, 4 hovering, 6 taking off, 8 landing).
  /// restarted: the navdata sequence counts from below where it was before a loss (the drone
  /// rebooted).
  void on_navdata(uint32_t state_bits, uint32_t control_state, bool restarted = false);
  /// No navdata for the timeout: the drone's state is unknown from now on.
  /// (Before the first navdata this changes nothing: a take-off requested at start waits.)
  void on_connection_lost();

  struct Cycle {
    std::string commands;           // AT commands of this cycle, in order ("AT*FTRIM=..\rAT*REF=..\r")
    bool pcmd_allowed = false;      // cmd_vel may be forwarded (meant to fly, airborne, no emergency)
    std::string unconfirmed;        // "emergency", "reset" or "takeoff": given up this cycle, navdata never showed it
    bool failsafe_landing = false;  // this cycle starts the landing after the blind hover
  };
  /// The commands of one cycle; `seq` is incremented for each command.
  Cycle cycle(uint32_t& seq);

  bool want_flying() const { return want_flying_; }
  /// EMERGENCY or RESET held, waiting for navdata to show it.
  bool edge_held() const { return held_ != Held::None; }
  /// Hovering without navdata (the first kBlindHoverCycles after a loss in flight).
  bool blind_hover() const { return blind_cycles_ > 0; }
  bool in_emergency() const { return known_ && emergency_; }
  bool connected() const { return known_; }
  uint32_t control_state() const { return control_state_; }

 private:
  bool airborne() const;
  bool landed() const;
  bool want_flying_ = false;
  bool known_ = false;      // navdata seen since start or since the last connection loss
  bool emergency_ = false;  // navdata emergency flag
  bool command_ack_ = false;
  uint32_t control_state_ = 0;
  enum class Held { None, Emergency, Reset };
  Held held_ = Held::None;
  int held_cycles_ = 0;
  int blind_cycles_ = 0;    // > 0: hovering blind, counting down to the failsafe landing
  int takeoff_cycles_ = 0;  // cycles of take-off level while navdata shows the drone on the ground
};

}  // namespace bilateral::protocols
