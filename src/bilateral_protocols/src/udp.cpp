#include "bilateral_protocols/udp.hpp"

#include <arpa/inet.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace bilateral::protocols {

sockaddr_in UdpSocket::address(const std::string& host, uint16_t port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  if (inet_pton(AF_INET, host.c_str(), &a.sin_addr) != 1)
    throw std::runtime_error("invalid IPv4 address '" + host + "'");
  return a;
}

UdpSocket::UdpSocket(const std::string& bind_address, uint16_t port, bool reuse_address) {
  const sockaddr_in a = address(bind_address, port);  // validate before owning a descriptor
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::runtime_error(std::string("socket: ") + std::strerror(errno));
  const int one = 1;
  if (reuse_address) ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd_);
    throw std::runtime_error("cannot bind UDP " + bind_address + ":" + std::to_string(port) + ": " + why);
  }
}

UdpSocket::~UdpSocket() {
  if (fd_ >= 0) ::close(fd_);
}

bool UdpSocket::send_to(const sockaddr_in& to, const void* data, std::size_t n) {
  return ::sendto(fd_, data, n, 0, reinterpret_cast<const sockaddr*>(&to), sizeof to) == static_cast<ssize_t>(n);
}

long UdpSocket::receive(void* buf, std::size_t cap, int timeout_ms, sockaddr_in* from) {
  pollfd p{fd_, POLLIN, 0};
  if (::poll(&p, 1, timeout_ms) <= 0) return -1;
  socklen_t len = sizeof(sockaddr_in);
  sockaddr_in src{};
  const ssize_t n = ::recvfrom(fd_, buf, cap, MSG_TRUNC, reinterpret_cast<sockaddr*>(&src), &len);
  if (n < 0) return -1;
  if (from) *from = src;
  return static_cast<long>(n);  // MSG_TRUNC: the real size, even when larger than cap
}

bool UdpSocket::wait_either(const UdpSocket& a, const UdpSocket& b, int timeout_ms) {
  pollfd p[2] = {{a.fd_, POLLIN, 0}, {b.fd_, POLLIN, 0}};
  return ::poll(p, 2, timeout_ms) > 0;
}

uint16_t UdpSocket::local_port() const {
  sockaddr_in a{};
  socklen_t len = sizeof a;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
  return ntohs(a.sin_port);
}

void UdpSocket::join_multicast(const std::string& group, const std::string& interface_address) {
  const sockaddr_in g = address(group, 0), i = address(interface_address, 0);
  if ((ntohl(g.sin_addr.s_addr) >> 28) != 0xE)
    throw std::runtime_error("'" + group + "' is not an IPv4 multicast group (224.0.0.0 - 239.255.255.255)");
  ip_mreq m{};
  m.imr_multiaddr = g.sin_addr;
  m.imr_interface = i.sin_addr;
  if (::setsockopt(fd_, IPPROTO_IP, IP_ADD_MEMBERSHIP, &m, sizeof m) != 0)
    throw std::runtime_error("cannot join multicast group " + group + " on " + interface_address + ": " +
                             std::strerror(errno));
}

}  // namespace bilateral::protocols
