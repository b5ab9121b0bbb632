// recorder: records all or selected contract topics into MCAP files with the ros2 profile
// (ros2msg schemas with dependencies, cdr messages, offered_qos_profiles metadata; chunked,
// indexed, with a summary), which `ros2 bag info/play` and Foxglove open. Ctrl-C/SIGTERM
// closes the file properly; a killed recorder leaves a file readable up to its last chunk.
// At exit it writes <name>.summary.json beside the file: per topic the samples received, the
// samples in the file and, from the writers' sequence numbers, the samples lost while matched.
#include <chrono>
#include <csignal>
#include <fstream>
#include <cstdio>
#include <memory>
#include <mutex>
#include <sstream>

#include "bilateral_dds/args.hpp"
#include "bilateral_dds/cdr.hpp"
#include "bilateral_dds/contract.hpp"
#include "bilateral_dds/message_text.hpp"
#include "bilateral_dds/pubsub.hpp"
#include "bilateral_dds/shutdown.hpp"
#include "bilateral_mcap/mcap.hpp"

namespace bd = bilateral::dds;
namespace mcap = bilateral::mcap;

namespace {
uint64_t now_ns() {
  return static_cast<uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
          .count());
}
template <class T, class = void>
struct HasHeader : std::false_type {};
template <class T>
struct HasHeader<T, std::void_t<decltype(std::declval<const T&>().header().stamp().sec())>> : std::true_type {};

class Recording {
 public:
  Recording(std::string base, mcap::WriterOptions o, double split_mb, double split_s)
      : base_(std::move(base)), o_(o), split_bytes_(split_mb * 1e6), split_ns_(split_s * 1e9) {
    open();
  }
  struct ChannelSpec {
    std::string topic, type, schema;
    bd::QosClass qos;
  };
  std::size_t add(const ChannelSpec& c) {
    specs_.push_back(c);
    register_channel(specs_.size() - 1);
    return specs_.size() - 1;
  }
  /// sequence: the DDS writer's sequence number of the sample (MCAP's "counter assigned by the
  /// publisher"), so a reader of the file sees which samples the recording missed.
  void write(std::size_t channel, uint64_t publish_time, uint64_t sequence, std::vector<uint8_t> data) {
    std::lock_guard<std::mutex> lock(m_);
    const uint64_t t = now_ns();
    if ((split_bytes_ > 0 && writer_->bytes_written() > split_bytes_) ||
        (split_ns_ > 0 && t - file_start_ > split_ns_)) {
      writer_->close();
      ++part_;
      open();
      for (std::size_t k = 0; k < specs_.size(); ++k) register_channel(k);
    }
    mcap::Message msg;
    msg.channel_id = ids_[channel];
    msg.sequence = static_cast<uint32_t>(sequence);
    msg.log_time = t;
    msg.publish_time = publish_time ? publish_time : t;
    msg.data = std::move(data);
    writer_->write(msg);
    ++count_;
    if (per_channel_.size() <= channel) per_channel_.resize(channel + 1, 0);
    ++per_channel_[channel];
  }
  uint64_t in_file(std::size_t channel) const {
    std::lock_guard<std::mutex> lock(m_);
    return channel < per_channel_.size() ? per_channel_[channel] : 0;
  }
  void close() {
    std::lock_guard<std::mutex> lock(m_);
    writer_->close();
  }
  uint64_t count() const { return count_; }
  const std::string& current() const { return path_; }

 private:
  void open() {
    path_ = part_ == 0 ? base_ : base_.substr(0, base_.size() - 5) + "_" + std::to_string(part_) + ".mcap";
    writer_ = std::make_unique<mcap::Writer>(path_, o_);
    file_start_ = now_ns();
    ids_.assign(specs_.size(), 0);
  }
  void register_channel(std::size_t k) {
    const auto& c = specs_[k];
    const uint16_t schema = writer_->add_schema(c.type, "ros2msg", c.schema);
    if (ids_.size() <= k) ids_.resize(k + 1);
    ids_[k] = writer_->add_channel(schema, c.topic, "cdr", {{"offered_qos_profiles", bd::offered_qos_yaml(c.qos)}});
  }
  std::string base_, path_;
  mcap::WriterOptions o_;
  double split_bytes_, split_ns_;
  int part_ = 0;
  uint64_t file_start_ = 0, count_ = 0;
  std::unique_ptr<mcap::Writer> writer_;
  std::vector<ChannelSpec> specs_;
  std::vector<uint16_t> ids_;
  std::vector<uint64_t> per_channel_;
  mutable std::mutex m_;
};
}  // namespace

int main(int argc, char** argv) {
  bd::set_log_identity("recorder");
  bd::NodeOptions opts;
  opts.name = "recorder";
  std::string out = "recording.mcap", topics;
  double split_mb = 0, split_s = 0;
  int chunk_kb = 256;
  bd::ArgParser p("recorder",
                  "Records contract topics into MCAP (ros2 profile) for ros2 bag and Foxglove.\n"
                  "SIGINT/SIGTERM closes the file with its summary.");
  p.option("--out", "FILE.mcap", "output file (default recording.mcap; split parts get _N)", &out);
  p.option("--topics", "LIST", "comma-separated ROS topics (default: every contract topic)", &topics);
  p.option("--split-size", "MB", "start a new file beyond this size (default: never)", &split_mb);
  p.option("--split-duration", "SECONDS", "start a new file after this long (default: never)", &split_s);
  p.option("--chunk-size", "KB", "chunk size; a killed recorder loses at most one chunk (default 256)", &chunk_kb);
  bool term_only = false;
  p.flag("--term-only",
         "stop on SIGTERM only and ignore SIGINT, so a Ctrl-C in the terminal stops the other components "
         "first and the launch script ends the recording after they have published their last samples",
         &term_only);
  p.dds_options(&opts);
  p.parse(argc, argv);
  bd::install_shutdown_handlers();
  if (term_only) std::signal(SIGINT, SIG_IGN);
  try {
    if (out.size() < 6 || out.substr(out.size() - 5) != ".mcap") throw std::invalid_argument("--out must end in .mcap");
    if (chunk_kb < 1) throw std::invalid_argument("--chunk-size must be at least 1 KB");
    std::vector<const bd::ContractTopic*> selected;
    if (topics.empty()) {
      for (const auto& t : bd::contract_topics()) selected.push_back(&t);
    } else {
      std::stringstream ss(topics);
      std::string name;
      while (std::getline(ss, name, ',')) {
        const auto* t = bd::find_contract_topic(name);
        if (t == nullptr)
          throw std::invalid_argument("'" + name + "' is not a contract topic (see bilateral_topic list)");
        selected.push_back(t);
      }
    }
    mcap::WriterOptions wo;
    wo.chunk_size = static_cast<std::size_t>(chunk_kb) * 1024;
    Recording rec(out, wo, split_mb, split_s);
    bd::Node node(opts);
    std::vector<std::shared_ptr<void>> subs;
    struct Recorded {
      std::string topic;
      bool reliable;
      std::size_t channel;
      const bd::EndpointCounters* counters;
    };
    std::vector<Recorded> recorded;
    for (const auto* t : selected) {
      bilateral_msgs_reflection::for_each_message_type([&](auto tag) {
        using T = typename decltype(tag)::type;
        using R = bilateral_msgs_reflection::Reflect<T>;
        if (t->type != R::ros_name) return;
        const std::size_t ch =
            rec.add({node.dds_topic(t->name).substr(2), t->type, bd::ros2msg_schema(t->type), t->qos});
        // The callback runs on the reader's thread once the subscriber exists; it asks the
        // subscriber for the sample's writer sequence number.
        auto self = std::make_shared<const bd::Subscriber<T>*>(nullptr);
        auto sub = std::make_shared<bd::Subscriber<T>>(node, t->name, t->qos, [&rec, ch, self](const T& msg) {
          std::vector<uint8_t> cdr;
          if (!bd::to_cdr(msg, cdr)) return;
          uint64_t stamp = 0;
          if constexpr (HasHeader<T>::value) {
            stamp = static_cast<uint64_t>(msg.header().stamp().sec()) * 1000000000ull + msg.header().stamp().nanosec();
          }
          rec.write(ch, stamp, *self ? (*self)->current_sequence() : 0, std::move(cdr));
        });
        *self = sub.get();
        recorded.push_back({t->name, bd::is_reliable(t->qos), ch, &sub->counters()});
        subs.push_back(sub);
      });
    }
    LOG_INFO("recording " << selected.size() << " topic(s) into " << out);
    while (!bd::wait_for_shutdown(std::chrono::milliseconds(200))) {
    }
    // Every writer still alive has had its chance to deliver: the launch scripts stop the
    // recorder last, after the other components (whose reliable writers wait for our
    // acknowledgements before they exit). Read the counts before the readers go away.
    std::ostringstream summary;
    uint64_t lost_reliable = 0;
    summary << "{\"file\":\"" << out << "\",\"messages\":" << rec.count() << ",\"topics\":{";
    for (std::size_t k = 0; k < recorded.size(); ++k) {
      const auto& r = recorded[k];
      const uint64_t lost = r.counters->lost;
      if (r.reliable) lost_reliable += lost;
      summary << (k ? "," : "") << "\"" << r.topic << "\":{\"reliable\":" << (r.reliable ? "true" : "false")
              << ",\"received\":" << r.counters->samples.load() << ",\"in_file\":" << rec.in_file(r.channel)
              << ",\"rejected\":" << r.counters->rejected.load() << ",\"writers\":" << r.counters->writers_seen.load()
              << ",\"lost\":" << lost << "}";
    }
    summary << "},\"lost_reliable\":" << lost_reliable << "}";
    subs.clear();
    rec.close();
    const std::string summary_path = out.substr(0, out.size() - 5) + ".summary.json";
    std::ofstream(summary_path) << summary.str() << "\n";
    std::fprintf(stderr, "recorder: %llu message(s) in %s; lost on reliable topics: %llu (summary: %s)\n",
                 static_cast<unsigned long long>(rec.count()), rec.current().c_str(),
                 static_cast<unsigned long long>(lost_reliable), summary_path.c_str());
    return 0;
  } catch (const bd::DdsSetupError& e) {
    LOG_ERROR(e.what());
    return 2;
  } catch (const std::exception& e) {
    LOG_ERROR(e.what());
    return 2;
  }
}
