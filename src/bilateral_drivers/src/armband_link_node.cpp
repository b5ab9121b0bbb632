#include "bilateral_drivers/armband_link_node.hpp"

#include <utility>
#include <vector>

#include "bilateral_app/convert.hpp"
#include "bilateral_dds/log.hpp"

namespace bilateral::drivers {

using protocols::DeviceFault;

ArmbandLinkNode::ArmbandLinkNode(const Config& cfg, Outputs out, double t0)
    : cfg_(cfg), out_(std::move(out)), t0_(t0), next_try_(t0) {
  proto_parser_init(&parser_);
}

bool ArmbandLinkNode::send(uint8_t cmd, std::initializer_list<uint8_t> payload) {
  uint8_t buf[PROTO_MAX_LEN + 4];
  const std::vector<uint8_t> pl(payload);
  const std::size_t n = proto_encode(cmd, pl.data(), static_cast<uint8_t>(pl.size()), buf);
  return out_.write(buf, n);
}

void ArmbandLinkNode::lost(protocols::DeviceFault kind, const std::string& why, double t) {
  open_ = false;
  connected_ = false;
  next_try_ = t + kRetryS;
  if (lost_kind_) return;  // one report per loss, not per attempt
  LOG_WARN("armband on " << cfg_.port_name << " lost: " << why);
  out_.faults.fault(kind, t, "haptic armband unreachable on " + cfg_.port_name + ": " + why, 1);
  lost_kind_ = kind;
}

void ArmbandLinkNode::on_opened(double t) {
  open_ = true;
  proto_parser_init(&parser_);
  hello_sent_ = t;
  last_reply_ = t;
  if (!send(PROTO_HELLO, {PROTO_VERSION})) lost(DeviceFault::NoData, "write failed", t);
}

void ArmbandLinkNode::on_open_failed(const std::string& why, double t) {
  lost(DeviceFault::NoAnswer, "cannot open (" + why + ")", t);
}

void ArmbandLinkNode::on_port_gone(double t) { lost(DeviceFault::NoData, "port closed", t); }

void ArmbandLinkNode::on_bytes(const uint8_t* data, std::size_t n, double t) {
  for (std::size_t i = 0; i < n && open_; ++i) {
    proto_frame f;
    const proto_result r = proto_feed(&parser_, data[i], ms(t), &f);
    if (r == PROTO_GOT_ERROR) {
      ++n_.garbled;
      LOG_WARN("garbled reply from the armband (error " << int(parser_.error) << ")");
    }
    if (r != PROTO_GOT_FRAME) continue;
    last_reply_ = t;
    if (f.cmd == PROTO_VERSION_REPLY && f.len >= 3) {
      if (f.payload[0] != PROTO_VERSION && f.payload[0] != kOldestVersion) {
        lost(DeviceFault::UnsupportedVersion,
             "protocol version " + std::to_string(f.payload[0]) + ", expected " + std::to_string(kOldestVersion) +
                 " or " + std::to_string(PROTO_VERSION),
             t);
        return;
      }
      connected_ = true;
      version_ = f.payload[0];
      LOG_INFO("armband connected on " << cfg_.port_name << ": firmware " << int(f.payload[1]) << "."
                                       << int(f.payload[2]));
      if (lost_kind_) {
        out_.faults.cleared(*lost_kind_, "haptic armband back on " + cfg_.port_name);
        lost_kind_.reset();
      }
    } else if ((f.cmd & PROTO_ACK_MASK) && f.cmd != PROTO_NACK && f.cmd != PROTO_DONE) {
      ++n_.acks;
    } else if (f.cmd == PROTO_NACK && f.len >= 2) {
      ++n_.nacks;
      LOG_WARN("armband refused command 0x" << std::hex << int(f.payload[1]) << std::dec << " (error "
                                            << int(f.payload[0]) << ")");
    } else if (f.cmd == PROTO_DONE) {
      ++n_.dones;
    }
  }
}

void ArmbandLinkNode::on_cue(const bilateral_msgs::msg::HapticCue& c) {
  if (queue_.size() < kQueueMax)
    queue_.push_back(c);
  else
    ++n_.cues_dropped;
}

void ArmbandLinkNode::tick(double t) {
  if (!open_) return;
  if (!connected_) {  // not our firmware, or not running
    if (t - hello_sent_ > kHelloTimeoutS) lost(DeviceFault::NoAnswer, "no answer to HELLO", t);
    return;
  }
  if (t - last_reply_ > kReplyTimeoutS) {  // the port is open but the firmware stopped answering
    lost(DeviceFault::NoData, "no reply to PING for " + std::to_string(kReplyTimeoutS).substr(0, 3) + " s", t);
    return;
  }
  while (!queue_.empty()) {
    const auto c = queue_.front();
    queue_.pop_front();
    // A fleet's cue names its UAV (version 2); one UAV's cue is a version 1 START, byte for byte.
    const bool identified = c.uav() != 0 && c.pattern() != 0;
    if (identified && (version_ < 2 || c.uav() > PE_IDENTITY_MAX)) ++n_.cues_unidentified;
    const bool ok = c.pattern() == 0 ? send(PROTO_STOP, {++seq_})
                    : identified && version_ >= 2 && c.uav() <= PE_IDENTITY_MAX
                        ? send(PROTO_START_PATTERN, {++seq_, c.pattern(), c.intensity(), c.uav()})
                        : send(PROTO_START_PATTERN, {++seq_, c.pattern(), c.intensity()});
    if (!ok) {
      lost(DeviceFault::NoData, "write failed", t);
      return;
    }
    ++n_.cues_sent;
    LOG_INFO("cue " << c.cue_number() << ": pattern " << int(c.pattern()) << ", UAV " << int(c.uav()) << " (seq "
                    << int(seq_) << ")");
  }
  if (t - last_ping_ >= kPingPeriodS) {
    last_ping_ = t;
    if (!send(PROTO_PING, {++seq_})) lost(DeviceFault::NoData, "write failed", t);
  }
}

void ArmbandLinkNode::stop() {
  if (open_) send(PROTO_STOP, {++seq_});
}

}  // namespace bilateral::drivers
