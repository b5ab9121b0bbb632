#include "bilateral_mcap/mcap.hpp"

#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace bilateral::mcap {
namespace {
constexpr uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};
enum Op : uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kStatistics = 0x0B,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

// Little-endian record building.
struct Buf {
  std::vector<uint8_t> b;
  template <class T>
  void num(T v) {
    for (std::size_t i = 0; i < sizeof(T); ++i) b.push_back(static_cast<uint8_t>(static_cast<uint64_t>(v) >> (8 * i)));
  }
  void str(const std::string& s) {
    num<uint32_t>(static_cast<uint32_t>(s.size()));
    b.insert(b.end(), s.begin(), s.end());
  }
  void raw(const uint8_t* p, std::size_t n) { b.insert(b.end(), p, p + n); }
  void raw(const std::vector<uint8_t>& v) { b.insert(b.end(), v.begin(), v.end()); }
};
std::vector<uint8_t> record(uint8_t op, const Buf& content) {
  Buf r;
  r.num<uint8_t>(op);
  r.num<uint64_t>(content.b.size());
  r.raw(content.b);
  return r.b;
}
Buf schema_content(const Schema& s) {
  Buf c;
  c.num<uint16_t>(s.id);
  c.str(s.name);
  c.str(s.encoding);
  c.num<uint32_t>(static_cast<uint32_t>(s.data.size()));
  c.raw(reinterpret_cast<const uint8_t*>(s.data.data()), s.data.size());
  return c;
}
Buf channel_content(const Channel& ch) {
  Buf c;
  c.num<uint16_t>(ch.id);
  c.num<uint16_t>(ch.schema_id);
  c.str(ch.topic);
  c.str(ch.message_encoding);
  Buf m;
  for (const auto& [k, v] : ch.metadata) {
    m.str(k);
    m.str(v);
  }
  c.num<uint32_t>(static_cast<uint32_t>(m.b.size()));
  c.raw(m.b);
  return c;
}
}  // namespace

uint32_t crc32(const uint8_t* data, std::size_t size, uint32_t crc) {
  // CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320), as zlib; chainable.
  static const auto table = [] {
    std::vector<uint32_t> t(256);
    for (uint32_t i = 0; i < 256; ++i) {
      uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  crc = ~crc;
  for (std::size_t i = 0; i < size; ++i) crc = table[(crc ^ data[i]) & 0xFF] ^ (crc >> 8);
  return ~crc;
}

Writer::Writer(const std::string& path, WriterOptions options) : path_(path), o_(std::move(options)) {
  f_ = std::fopen(path.c_str(), "wb");
  if (f_ == nullptr) throw std::runtime_error("cannot open '" + path + "' for writing");
  out(std::vector<uint8_t>(kMagic, kMagic + 8));
  Buf h;
  h.str(o_.profile);
  h.str(o_.library);
  out(record(kHeader, h));
  std::fflush(f_);
}

Writer::~Writer() {
  try {
    close();
  } catch (...) {
  }
}

void Writer::out(const std::vector<uint8_t>& bytes, bool data_crc) {
  if (std::fwrite(bytes.data(), 1, bytes.size(), f_) != bytes.size()) {
    throw std::runtime_error("write to '" + path_ + "' failed (disk full?)");
  }
  if (data_crc) data_crc_ = crc32(bytes.data(), bytes.size(), data_crc_);
  offset_ += bytes.size();
}

uint16_t Writer::add_schema(const std::string& name, const std::string& encoding, const std::string& data) {
  schemas_.push_back({static_cast<uint16_t>(schemas_.size() + 1), name, encoding, data});
  schema_in_chunk_.push_back(false);
  return schemas_.back().id;
}

uint16_t Writer::add_channel(uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                             const std::map<std::string, std::string>& metadata) {
  channels_.push_back({static_cast<uint16_t>(channels_.size() + 1), schema_id, topic, message_encoding, metadata});
  channel_in_chunk_.push_back(false);
  return channels_.back().id;
}

void Writer::write(const Message& m) {
  if (closed_) throw std::logic_error("MCAP writer already closed");
  if (m.channel_id == 0 || m.channel_id > channels_.size()) throw std::invalid_argument("unknown MCAP channel id");
  // Each chunk carries the schema and channel records its messages need, so any complete
  // chunk can be read on its own (a killed recorder's file).
  const Channel& ch = channels_[m.channel_id - 1];
  if (ch.schema_id != 0 && !schema_in_chunk_[ch.schema_id - 1]) {
    const auto r = record(kSchema, schema_content(schemas_[ch.schema_id - 1]));
    chunk_.insert(chunk_.end(), r.begin(), r.end());
    schema_in_chunk_[ch.schema_id - 1] = true;
  }
  if (!channel_in_chunk_[m.channel_id - 1]) {
    const auto r = record(kChannel, channel_content(ch));
    chunk_.insert(chunk_.end(), r.begin(), r.end());
    channel_in_chunk_[m.channel_id - 1] = true;
  }
  chunk_index_[m.channel_id].push_back({m.log_time, chunk_.size()});
  Buf c;
  c.num<uint16_t>(m.channel_id);
  c.num<uint32_t>(m.sequence);
  c.num<uint64_t>(m.log_time);
  c.num<uint64_t>(m.publish_time);
  c.raw(m.data);
  const auto r = record(kMessage, c);
  chunk_.insert(chunk_.end(), r.begin(), r.end());
  chunk_start_ = std::min(chunk_start_, m.log_time);
  chunk_end_ = std::max(chunk_end_, m.log_time);
  ++message_count_;
  ++per_channel_[m.channel_id];
  first_time_ = std::min(first_time_, m.log_time);
  last_time_ = std::max(last_time_, m.log_time);
  if (chunk_.size() >= o_.chunk_size) flush_chunk();
}

void Writer::flush_chunk() {
  if (chunk_.empty()) return;
  ChunkIndex ci{};
  ci.start_time = chunk_start_;
  ci.end_time = chunk_end_;
  ci.chunk_offset = offset_;
  ci.uncompressed_size = chunk_.size();
  Buf c;
  c.num<uint64_t>(chunk_start_);
  c.num<uint64_t>(chunk_end_);
  c.num<uint64_t>(chunk_.size());
  c.num<uint32_t>(crc32(chunk_.data(), chunk_.size()));
  c.str("");  // no compression
  c.num<uint64_t>(chunk_.size());
  c.raw(chunk_);
  const auto rec = record(kChunk, c);
  out(rec);
  ci.chunk_length = rec.size();
  const uint64_t index_start = offset_;
  for (const auto& [channel, entries] : chunk_index_) {
    ci.index_offsets[channel] = offset_;
    Buf mi;
    mi.num<uint16_t>(channel);
    mi.num<uint32_t>(static_cast<uint32_t>(entries.size() * 16));
    for (const auto& [t, off] : entries) {
      mi.num<uint64_t>(t);
      mi.num<uint64_t>(off);
    }
    out(record(kMessageIndex, mi));
  }
  ci.index_length = offset_ - index_start;
  chunks_.push_back(ci);
  chunk_.clear();
  chunk_index_.clear();
  chunk_start_ = UINT64_MAX;
  chunk_end_ = 0;
  std::fill(schema_in_chunk_.begin(), schema_in_chunk_.end(), false);
  std::fill(channel_in_chunk_.begin(), channel_in_chunk_.end(), false);
  std::fflush(f_);  // complete chunks survive a crash
}

void Writer::close() {
  if (closed_ || f_ == nullptr) return;
  flush_chunk();
  Buf de;
  de.num<uint32_t>(data_crc_);
  out(record(kDataEnd, de));
  // Summary section; its CRC runs from here through the footer's summary_offset_start.
  uint32_t summary_crc = 0;
  auto sum = [&](const std::vector<uint8_t>& bytes) {
    out(bytes, false);
    summary_crc = crc32(bytes.data(), bytes.size(), summary_crc);
  };
  const uint64_t summary_start = offset_;
  const uint64_t schema_start = offset_;
  for (const auto& s : schemas_) sum(record(kSchema, schema_content(s)));
  const uint64_t channel_start = offset_;
  for (const auto& ch : channels_) sum(record(kChannel, channel_content(ch)));
  const uint64_t stats_start = offset_;
  Buf st;
  st.num<uint64_t>(message_count_);
  st.num<uint16_t>(static_cast<uint16_t>(schemas_.size()));
  st.num<uint32_t>(static_cast<uint32_t>(channels_.size()));
  st.num<uint32_t>(0);  // attachments
  st.num<uint32_t>(0);  // metadata
  st.num<uint32_t>(static_cast<uint32_t>(chunks_.size()));
  st.num<uint64_t>(message_count_ ? first_time_ : 0);
  st.num<uint64_t>(message_count_ ? last_time_ : 0);
  Buf counts;
  for (const auto& [ch, n] : per_channel_) {
    counts.num<uint16_t>(ch);
    counts.num<uint64_t>(n);
  }
  st.num<uint32_t>(static_cast<uint32_t>(counts.b.size()));
  st.raw(counts.b);
  sum(record(kStatistics, st));
  const uint64_t chunk_index_start = offset_;
  for (const auto& ci : chunks_) {
    Buf c;
    c.num<uint64_t>(ci.start_time);
    c.num<uint64_t>(ci.end_time);
    c.num<uint64_t>(ci.chunk_offset);
    c.num<uint64_t>(ci.chunk_length);
    Buf offs;
    for (const auto& [ch, off] : ci.index_offsets) {
      offs.num<uint16_t>(ch);
      offs.num<uint64_t>(off);
    }
    c.num<uint32_t>(static_cast<uint32_t>(offs.b.size()));
    c.raw(offs.b);
    c.num<uint64_t>(ci.index_length);
    c.str("");
    c.num<uint64_t>(ci.uncompressed_size);  // compressed size = uncompressed (no compression)
    c.num<uint64_t>(ci.uncompressed_size);
    sum(record(kChunkIndex, c));
  }
  const uint64_t summary_offset_start = offset_;
  auto group = [&](uint8_t op, uint64_t start, uint64_t end) {
    if (end == start) return;
    Buf g;
    g.num<uint8_t>(op);
    g.num<uint64_t>(start);
    g.num<uint64_t>(end - start);
    sum(record(kSummaryOffset, g));
  };
  group(kSchema, schema_start, channel_start);
  group(kChannel, channel_start, stats_start);
  group(kStatistics, stats_start, chunk_index_start);
  group(kChunkIndex, chunk_index_start, summary_offset_start);
  Buf footer_head;
  footer_head.num<uint8_t>(kFooter);
  footer_head.num<uint64_t>(20);
  footer_head.num<uint64_t>(summary_start);
  footer_head.num<uint64_t>(summary_offset_start);
  sum(footer_head.b);
  Buf tail;
  tail.num<uint32_t>(summary_crc);
  tail.raw(kMagic, 8);
  out(tail.b, false);
  std::fclose(f_);
  f_ = nullptr;
  closed_ = true;
}

}  // namespace bilateral::mcap

namespace bilateral::mcap {
namespace {
// Bounds-checked little-endian cursor; throws std::out_of_range when a record is cut short.
struct Cursor {
  const uint8_t* p;
  std::size_t n, i = 0;
  template <class T>
  T num() {
    if (i + sizeof(T) > n) throw std::out_of_range("record truncated");
    uint64_t v = 0;
    for (std::size_t k = 0; k < sizeof(T); ++k) v |= static_cast<uint64_t>(p[i + k]) << (8 * k);
    i += sizeof(T);
    return static_cast<T>(v);
  }
  std::string str() {
    const uint32_t len = num<uint32_t>();
    if (i + len > n) throw std::out_of_range("string truncated");
    std::string s(reinterpret_cast<const char*>(p + i), len);
    i += len;
    return s;
  }
};

Schema parse_schema(Cursor c) {
  Schema s;
  s.id = c.num<uint16_t>();
  s.name = c.str();
  s.encoding = c.str();
  s.data = c.str();
  return s;
}
Channel parse_channel(Cursor c) {
  Channel ch;
  ch.id = c.num<uint16_t>();
  ch.schema_id = c.num<uint16_t>();
  ch.topic = c.str();
  ch.message_encoding = c.str();
  const uint32_t len = c.num<uint32_t>();
  const std::size_t end = c.i + len;
  while (c.i < end) {
    const std::string k = c.str();
    ch.metadata[k] = c.str();
  }
  return ch;
}
template <class V>
void add_unique(V& v, const typename V::value_type& x) {
  for (const auto& e : v)
    if (e.id == x.id) return;
  v.push_back(x);
}
}  // namespace

ReadResult read_file(const std::string& path) {
  ReadResult r;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    r.error = "cannot open '" + path + "'";
    return r;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string all = ss.str();
  const auto* b = reinterpret_cast<const uint8_t*>(all.data());
  const std::size_t n = all.size();
  if (n < 8 || std::memcmp(b, kMagic, 8) != 0) {
    r.error = "no MCAP magic at the start";
    return r;
  }
  std::size_t pos = 8;
  std::map<uint64_t, uint64_t> chunk_lengths;        // offset -> length of every chunk seen
  std::map<uint64_t, uint64_t> last_chunk_messages;  // offset in chunk records -> log_time
  bool in_summary = false;
  uint64_t summary_start_seen = 0;
  try {
    while (true) {
      if (pos + 9 > n) throw std::out_of_range("file ends inside a record header");
      const uint8_t op = b[pos];
      Cursor len{b + pos + 1, 8};
      const uint64_t size = len.num<uint64_t>();
      if (pos + 9 + size > n) throw std::out_of_range("file ends inside a record (opcode " + std::to_string(op) + ")");
      Cursor c{b + pos + 9, static_cast<std::size_t>(size)};
      const std::size_t record_start = pos;
      pos += 9 + size;
      switch (op) {
        case kHeader:  // profile and library: any profile is readable
          break;
        case kSchema:
          add_unique(r.schemas, parse_schema(c));
          break;
        case kChannel:
          add_unique(r.channels, parse_channel(c));
          break;
        case kChunk: {
          c.num<uint64_t>();
          c.num<uint64_t>();
          const uint64_t usize = c.num<uint64_t>();
          const uint32_t crc = c.num<uint32_t>();
          if (!c.str().empty()) throw std::runtime_error("compressed chunks are not supported");
          const uint64_t rlen = c.num<uint64_t>();
          if (rlen != usize || c.i + rlen > c.n) throw std::runtime_error("chunk sizes inconsistent");
          const uint8_t* recs = c.p + c.i;
          if (crc != 0 && crc32(recs, rlen) != crc) throw std::runtime_error("chunk CRC mismatch");
          last_chunk_messages.clear();
          std::size_t q = 0;
          while (q < rlen) {
            Cursor h{recs + q, static_cast<std::size_t>(rlen - q)};
            const uint8_t iop = h.num<uint8_t>();
            const uint64_t isize = h.num<uint64_t>();
            if (q + 9 + isize > rlen) throw std::runtime_error("record crosses the chunk's end");
            Cursor ic{recs + q + 9, static_cast<std::size_t>(isize)};
            if (iop == kSchema)
              add_unique(r.schemas, parse_schema(ic));
            else if (iop == kChannel)
              add_unique(r.channels, parse_channel(ic));
            else if (iop == kMessage) {
              Message m;
              m.channel_id = ic.num<uint16_t>();
              m.sequence = ic.num<uint32_t>();
              m.log_time = ic.num<uint64_t>();
              m.publish_time = ic.num<uint64_t>();
              m.data.assign(ic.p + ic.i, ic.p + ic.n);
              last_chunk_messages[q] = m.log_time;
              r.messages.push_back(std::move(m));
            }
            q += 9 + isize;
          }
          chunk_lengths[record_start] = 9 + size;
          ++r.chunk_count;
          break;
        }
        case kMessageIndex: {
          c.num<uint16_t>();
          const uint32_t len = c.num<uint32_t>();
          for (uint32_t k = 0; k < len / 16; ++k) {
            const uint64_t t = c.num<uint64_t>(), off = c.num<uint64_t>();
            const auto it = last_chunk_messages.find(off);
            if (it == last_chunk_messages.end() || it->second != t) {
              throw std::runtime_error("message index entry does not point at a message of its chunk");
            }
          }
          break;
        }
        case kDataEnd: {
          const uint32_t crc = c.num<uint32_t>();
          if (crc != 0 && crc32(b, record_start) != crc) throw std::runtime_error("data section CRC mismatch");
          in_summary = true;
          summary_start_seen = pos;
          break;
        }
        case kStatistics:
          r.statistics_message_count = c.num<uint64_t>();
          r.has_summary = true;
          break;
        case kChunkIndex: {
          c.num<uint64_t>();
          c.num<uint64_t>();
          const uint64_t off = c.num<uint64_t>(), length = c.num<uint64_t>();
          const auto it = chunk_lengths.find(off);
          if (it == chunk_lengths.end() || it->second != length)
            throw std::runtime_error("chunk index points at no chunk");
          ++r.chunk_index_count;
          break;
        }
        case kSummaryOffset:
          break;
        case kFooter: {
          const uint64_t summary_start = c.num<uint64_t>();
          c.num<uint64_t>();
          const uint32_t crc = c.num<uint32_t>();
          if (!in_summary) throw std::runtime_error("footer before the data end record");
          if (summary_start != 0 && summary_start != summary_start_seen)
            throw std::runtime_error("footer summary_start is wrong");
          const std::size_t crc_from = summary_start != 0 ? summary_start : record_start;
          if (crc != 0 && crc32(b + crc_from, record_start + 9 + 16 - crc_from) != crc) {
            throw std::runtime_error("summary CRC mismatch");
          }
          if (pos + 8 != n || std::memcmp(b + pos, kMagic, 8) != 0)
            throw std::runtime_error("no MCAP magic at the end");
          r.complete = true;
          return r;
        }
        default:
          break;  // records this reader does not need
      }
    }
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  return r;
}

}  // namespace bilateral::mcap
