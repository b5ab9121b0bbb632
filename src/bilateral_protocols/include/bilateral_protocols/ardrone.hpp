// AR.Drone 2.0 wire protocols (SDK 2.0 developer guide; the conventions ardrone_autonomy uses):
//  - AT commands, UDP port 5556, ASCII, one per line ending "\r", each with a sequence number
//    that must increase; floats travel as the decimal of their IEEE-754 bits read as int32.
//  - navdata, UDP port 5554: header 0x55667788, drone state, sequence, vision flag, then
//    options (id u16, size u16 including these 4 bytes, data); option 0 "demo" carries the
//    control state, battery, angles (millidegrees), altitude (mm) and velocities (mm/s);
//    option 0xFFFF holds a checksum: the sum of every preceding byte as uint32.
// Pure functions: no sockets, no clock.
#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace bilateral::protocols {

inline constexpr uint16_t kArdroneAtPort = 5556;
inline constexpr uint16_t kArdroneNavdataPort = 5554;
inline constexpr uint32_t kNavdataHeader = 0x55667788;

/// The IEEE-754 bits of f as a signed 32-bit integer (AT*PCMD's float encoding).
int32_t float_as_int(float f);

// AT*REF arguments: bits 18, 20, 22, 24 and 28 are always set; 9 = take off, 8 = emergency.
inline constexpr uint32_t kRefBase = 290717696u;
inline constexpr uint32_t kRefTakeoff = kRefBase | (1u << 9);
inline constexpr uint32_t kRefEmergency = kRefBase | (1u << 8);

std::string at_ref(uint32_t seq, uint32_t bits);
/// AT*PCMD from an ardrone_autonomy cmd_vel (fractions in [-1, 1], clamped): roll = -linear.y,
/// pitch = -linear.x, gaz = linear.z, yaw = -angular.z; all zero -> flag 0 (hover mode).
std::string at_pcmd(uint32_t seq, double linear_x, double linear_y, double linear_z, double angular_z);
std::string at_comwdg(uint32_t seq);
std::string at_config(uint32_t seq, const std::string& key, const std::string& value);

struct Navdata {
  uint32_t state = 0;
  uint32_t sequence = 0;
  bool has_demo = false;
  uint32_t ctrl_state = 0;
  uint32_t battery_percent = 0;
  float theta_mdeg = 0, phi_mdeg = 0, psi_mdeg = 0;  // pitch, roll, yaw
  int32_t altitude_mm = 0;
  float vx_mm_s = 0, vy_mm_s = 0, vz_mm_s = 0;
};
/// Parses one navdata datagram; nullopt with the reason for a bad header, a truncated or
/// overlong option, a missing or wrong checksum.
std::optional<Navdata> parse_navdata(const uint8_t* data, std::size_t size, std::string* error);

}  // namespace bilateral::protocols
