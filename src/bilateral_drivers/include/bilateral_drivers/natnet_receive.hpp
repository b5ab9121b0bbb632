// optitrack_driver's receive turn, apart from its shell so it is tested with real sockets: Motive
// may send frames to the command socket (unicast servers answer the CONNECT's address) or to the
// data port, so the turn wakes for a datagram on either socket at once, then hands every waiting
// datagram to the client, the command socket's first. (Polling one socket while blocking on the
// other made command-socket frames wait for the other's timeout.)
#pragma once
#include <functional>
#include <vector>

#include "bilateral_drivers/natnet_client_node.hpp"
#include "bilateral_protocols/udp.hpp"

namespace bilateral::drivers {

/// Waits up to timeout_ms for a datagram on cmd or data, then delivers every waiting one to
/// client.on_packet() stamped with now(). Returns how many it delivered.
inline int natnet_receive_turn(NatNetClientNode& client, protocols::UdpSocket& cmd, protocols::UdpSocket& data,
                               int timeout_ms, const std::function<double()>& now, std::vector<uint8_t>& buf) {
  protocols::UdpSocket::wait_either(cmd, data, timeout_ms);
  int delivered = 0;
  long n;
  while ((n = cmd.receive(buf.data(), buf.size(), 0)) >= 0) {
    client.on_packet(buf.data(), static_cast<std::size_t>(n), now(), true);
    ++delivered;
  }
  while ((n = data.receive(buf.data(), buf.size(), 0)) >= 0) {
    client.on_packet(buf.data(), static_cast<std::size_t>(n), now(), false);
    ++delivered;
  }
  return delivered;
}

}  // namespace bilateral::drivers
