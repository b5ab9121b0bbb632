// A small non-blocking UDP socket on IPv4 (drivers and emulators), closed by its destructor.
#pragma once
#include <netinet/in.h>

#include <cstdint>
#include <string>

namespace bilateral::protocols {

class UdpSocket {
 public:
  /// Binds to bind_address:port (port 0 = any); throws std::runtime_error with the reason.
  /// reuse_address lets several receivers share a multicast port (SO_REUSEADDR).
  UdpSocket(const std::string& bind_address, uint16_t port, bool reuse_address = false);
  ~UdpSocket();
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  static sockaddr_in address(const std::string& host, uint16_t port);  // throws on a bad address
  bool send_to(const sockaddr_in& to, const void* data, std::size_t n);
  /// Waits up to timeout_ms for one datagram; returns its size (0..cap), or -1 on timeout.
  long receive(void* buf, std::size_t cap, int timeout_ms, sockaddr_in* from = nullptr);
  uint16_t local_port() const;
  /// Waits up to timeout_ms until a datagram waits on a or b; false on timeout. (A driver with
  /// two sockets wakes for either at once, instead of polling one while the other waits.)
  static bool wait_either(const UdpSocket& a, const UdpSocket& b, int timeout_ms);
  /// Joins the IPv4 multicast group (224.0.0.0/4) on the interface with the given address
  /// ("0.0.0.0": the kernel's choice); throws std::runtime_error with the reason. Only for LAN
  /// configurations a user picks (e.g. Motive streaming multicast): never by default.
  void join_multicast(const std::string& group, const std::string& interface_address);

 private:
  int fd_ = -1;
};

}  // namespace bilateral::protocols
