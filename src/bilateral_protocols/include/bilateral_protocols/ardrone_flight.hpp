// The AR.Drone's flight state as the driver must track it, driven by navdata (no sockets, no
// clock): what each 30 ms cycle sends, given the requests (/uav/flight_command) and the drone's
// own state bits. The rules, from the AR.Drone SDK 2.0 developer guide and its ardrone_api.h:
//  - AT*REF is sent every cycle: take-off bit 9 while the drone is meant to fly, else the base.
//  - The emergency bit 8 acts on its rising edge and toggles the drone's emergency: it is set for
//    one cycle only, and only when it applies (EMERGENCY on a drone not in emergency; RESET only
//    on one whose navdata emergency flag, bit 31, is set: the same edge on a drone flying
//    normally would cut its motors).
//  - AT*FTRIM (flat trim) precedes each take-off from the ground; take-off in emergency is refused.
//  - navdata's command-ACK bit 6 set (a CONFIG was received) is answered by AT*CTRL=seq,5,0.
//  - A drone that stopped sending navdata is not assumed flying when it returns (e.g. after a
//    battery swap): take-off needs a new request.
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
  /// Applies a request; returns "" when accepted, else why it is refused (for the warning).
  std::string request(Request r);
  /// Every valid navdata datagram: the drone state bits and the control state (the demo
  /// option's ctrl_state >> 16: 2 landed, 3 flying, 4 hovering, 6 taking off, 8 landing).
  void on_navdata(uint32_t state_bits, uint32_t control_state);
  /// No navdata for the timeout: the drone's state is unknown from now on.
  /// (Before the first navdata this changes nothing: a take-off requested at start waits.)
  void on_connection_lost();

  struct Cycle {
    std::string commands;       // AT commands of this cycle, in order ("AT*FTRIM=..\rAT*REF=..\r")
    bool pcmd_allowed = false;  // cmd_vel may be forwarded (meant to fly, airborne, no emergency)
  };
  /// The commands of one cycle; `seq` is incremented for each command.
  Cycle cycle(uint32_t& seq);

  bool want_flying() const { return want_flying_; }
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
  bool edge_pending_ = false;
  bool trim_pending_ = false;
};

}  // namespace bilateral::protocols
