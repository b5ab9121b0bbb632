// The driver node tests' lossy link: what a UDP link between the device and its driver does to a
// stream of datagrams, deterministically (the system tests use tests/support/udp_relay for the
// same over real sockets). The device side makes the stream; the link returns what arrives and
// when; the test feeds that to the node and asserts the driver's documented behaviour.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace bilateral::drivers::test {

struct Datagram {
  double t;  // when it was sent (device side) or arrives (driver side)
  std::vector<uint8_t> bytes;
};

enum class Impairment {
  DropOne,    // the datagram at index `n` is lost
  DropEvery,  // every nth is lost
  Delay,      // every datagram arrives `delay_s` late, in order
  Duplicate,  // every nth arrives twice
  Reorder,    // every nth arrives after the one that follows it
  Silence,    // nothing arrives from `silence_at` for `silence_s` (a link outage)
};

inline const char* name(Impairment i) {
  switch (i) {
    case Impairment::DropOne:
      return "drop one";
    case Impairment::DropEvery:
      return "drop 1 in n";
    case Impairment::Delay:
      return "delay";
    case Impairment::Duplicate:
      return "duplicate";
    case Impairment::Reorder:
      return "reorder";
    case Impairment::Silence:
      return "silence";
  }
  return "?";
}

struct LinkSettings {
  std::size_t n = 10;
  double delay_s = 0.05;
  double silence_at = 1.0, silence_s = 1.5;
};

/// What arrives of `sent`, in arrival order.
inline std::vector<Datagram> through_link(const std::vector<Datagram>& sent, Impairment what,
                                          const LinkSettings& s = {}) {
  std::vector<Datagram> out;
  for (std::size_t k = 0; k < sent.size(); ++k) {
    const Datagram& d = sent[k];
    switch (what) {
      case Impairment::DropOne:
        if (k != s.n) out.push_back(d);
        break;
      case Impairment::DropEvery:
        if ((k + 1) % s.n != 0) out.push_back(d);
        break;
      case Impairment::Delay:
        out.push_back({d.t + s.delay_s, d.bytes});
        break;
      case Impairment::Duplicate:
        out.push_back(d);
        if ((k + 1) % s.n == 0) out.push_back(d);
        break;
      case Impairment::Reorder:
        if ((k + 1) % s.n == 0 && k + 1 < sent.size()) {
          out.push_back(sent[k + 1]);               // the next one overtakes it
          out.push_back({sent[k + 1].t, d.bytes});  // and it arrives just after
          ++k;
        } else {
          out.push_back(d);
        }
        break;
      case Impairment::Silence:
        if (d.t < s.silence_at || d.t >= s.silence_at + s.silence_s) out.push_back(d);
        break;
    }
  }
  return out;
}

inline const std::vector<Impairment>& every_impairment() {
  static const std::vector<Impairment> all = {Impairment::DropOne,   Impairment::DropEvery, Impairment::Delay,
                                              Impairment::Duplicate, Impairment::Reorder,   Impairment::Silence};
  return all;
}

}  // namespace bilateral::drivers::test
