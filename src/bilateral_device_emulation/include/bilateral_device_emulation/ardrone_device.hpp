// The AR.Drone 2.0's side of its protocols (AR.Drone SDK 2.0 developer guide, ch. 6 and 7;
// navdata_common.h's navdata_demo_t): the navdata datagrams it sends to port 5554 -- header
// 0x55667788, state bits, sequence, vision flag, the 148-byte demo option (tag 0), the checksum
// option (tag 0xFFFF: the byte sum of everything before it) -- and a reader of the AT commands
// it receives on port 5556.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace bilateral::device_side {

struct DroneTelemetry {
  uint32_t state_bits = 0;  // bit 0 flying, 6 command ACK, 31 emergency, ...
  uint32_t sequence = 0;
  uint32_t control_state = 2;  // major control state (2 landed, 3 flying, 4 hovering, 6 taking off, 8 landing)
  uint32_t battery_percent = 100;
  float pitch_mdeg = 0, roll_mdeg = 0, yaw_mdeg = 0;
  int32_t altitude_mm = 0;
  float vx_mm_s = 0, vy_mm_s = 0, vz_mm_s = 0;
};

/// One navdata datagram with the demo option and the checksum.
std::vector<uint8_t> navdata_datagram(const DroneTelemetry& t);

/// One AT command as the drone reads it: "AT*<NAME>=<seq>[,<arg>...]" ending in CR.
struct ReceivedAt {
  std::string name;
  uint32_t seq = 0;
  std::vector<std::string> args;
};
/// Splits a datagram at CR; a command that does not follow the syntax is counted in *bad and
/// skipped (the drone ignores it).
std::vector<ReceivedAt> read_at_commands(const uint8_t* data, std::size_t size, std::size_t* bad);
/// An AT*PCMD argument (a float sent as the int32 of its IEEE-754 bits) back to the float.
float at_float_argument(const std::string& arg);

}  // namespace bilateral::device_side
