// SPDX-License-Identifier: Apache-2.0
#include "daemon/record/log_format.hpp"

#include <boost/crc.hpp>
#include <cstring>

namespace navd::record {
namespace {

void put_u8(std::vector<std::uint8_t>& out, std::uint8_t v) { out.push_back(v); }
void put_u16(std::vector<std::uint8_t>& out, std::uint16_t v) {
  out.push_back(static_cast<std::uint8_t>(v));
  out.push_back(static_cast<std::uint8_t>(v >> 8));
}
void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}
void put_u64(std::vector<std::uint8_t>& out, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}
void put_string(std::vector<std::uint8_t>& out, std::string_view s) {
  put_u32(out, static_cast<std::uint32_t>(s.size()));
  out.insert(out.end(), s.begin(), s.end());
}

std::uint64_t get_le(const std::uint8_t* p, int n) {
  std::uint64_t v = 0;
  for (int i = n - 1; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}

/// Bounds-checked little-endian reader over a byte span.
class Cursor {
 public:
  explicit Cursor(std::span<const std::uint8_t> b) : b_(b) {}
  bool u16(std::uint16_t& v) { return take(2, v); }
  bool u32(std::uint32_t& v) { return take(4, v); }
  bool i64(std::int64_t& v) {
    std::uint64_t u = 0;
    if (!take(8, u)) return false;
    v = static_cast<std::int64_t>(u);
    return true;
  }
  bool str(std::string& s) {
    std::uint32_t n = 0;
    if (!u32(n) || n > b_.size() - pos_) return false;
    s.assign(reinterpret_cast<const char*>(b_.data() + pos_), n);
    pos_ += n;
    return true;
  }
  std::size_t pos() const { return pos_; }

 private:
  template <class T>
  bool take(std::size_t n, T& v) {
    if (b_.size() - pos_ < n) return false;
    v = static_cast<T>(get_le(b_.data() + pos_, static_cast<int>(n)));
    pos_ += n;
    return true;
  }
  std::span<const std::uint8_t> b_;
  std::size_t pos_ = 0;
};

}  // namespace

const char* to_string(RecordType t) {
  switch (t) {
    case RecordType::raw_chunk: return "raw_chunk";
    case RecordType::pps_edge: return "pps_edge";
    case RecordType::marker: return "marker";
  }
  return "unknown";
}

bool is_known(std::uint8_t type) {
  return type >= static_cast<std::uint8_t>(RecordType::raw_chunk) &&
         type <= static_cast<std::uint8_t>(RecordType::marker);
}

std::uint32_t crc32(std::span<const std::uint8_t> bytes) {
  boost::crc_32_type crc;
  crc.process_bytes(bytes.data(), bytes.size());
  return crc.checksum();
}

void append_header(std::vector<std::uint8_t>& out, const LogHeader& header) {
  const std::size_t start = out.size();
  out.insert(out.end(), kMagic.begin(), kMagic.end());
  put_u16(out, kFormatVersion);
  const std::size_t length_at = out.size();
  put_u32(out, 0);  // body length, patched below
  const std::size_t body_start = out.size();
  put_string(out, header.navd_version);
  put_u64(out, static_cast<std::uint64_t>(header.created_utc_ns));
  put_string(out, header.config_text);
  put_u16(out, static_cast<std::uint16_t>(header.sources.size()));
  for (const SourceInfo& s : header.sources) {
    put_u16(out, s.id);
    put_string(out, s.name);
    put_string(out, s.kind);
    put_string(out, s.protocol);
  }
  const auto body_length = static_cast<std::uint32_t>(out.size() - body_start);
  for (int i = 0; i < 4; ++i) out[length_at + i] = static_cast<std::uint8_t>(body_length >> (8 * i));
  put_u32(out, crc32(std::span(out).subspan(start)));
}

void append_record(std::vector<std::uint8_t>& out, RecordType type, std::uint16_t source,
                   std::int64_t t_mono_ns, std::span<const std::uint8_t> payload) {
  const std::size_t start = out.size();
  put_u8(out, static_cast<std::uint8_t>(type));
  put_u16(out, source);
  put_u64(out, static_cast<std::uint64_t>(t_mono_ns));
  put_u32(out, static_cast<std::uint32_t>(payload.size()));
  out.insert(out.end(), payload.begin(), payload.end());
  put_u32(out, crc32(std::span(out).subspan(start)));
}

std::array<std::uint8_t, kPpsPayloadBytes> encode_pps(const PpsPayload& pps) {
  std::array<std::uint8_t, kPpsPayloadBytes> b{};
  const auto t = static_cast<std::uint64_t>(pps.time_ns);
  for (int i = 0; i < 8; ++i) b[i] = static_cast<std::uint8_t>(t >> (8 * i));
  b[8] = static_cast<std::uint8_t>(pps.clock);
  for (int i = 0; i < 8; ++i) b[9 + i] = static_cast<std::uint8_t>(pps.sequence >> (8 * i));
  return b;
}

std::optional<PpsPayload> decode_pps(std::span<const std::uint8_t> payload) {
  if (payload.size() != kPpsPayloadBytes || payload[8] > static_cast<std::uint8_t>(PpsClock::realtime))
    return std::nullopt;
  PpsPayload p;
  p.time_ns = static_cast<std::int64_t>(get_le(payload.data(), 8));
  p.clock = static_cast<PpsClock>(payload[8]);
  p.sequence = get_le(payload.data() + 9, 8);
  return p;
}

std::optional<HeaderPreamble> decode_preamble(std::span<const std::uint8_t, kHeaderPreambleBytes> bytes,
                                              std::string& error) {
  if (std::memcmp(bytes.data(), kMagic.data(), kMagic.size()) != 0) {
    error = "not a navd log (bad magic)";
    return std::nullopt;
  }
  HeaderPreamble p;
  p.format_version = static_cast<std::uint16_t>(get_le(bytes.data() + 8, 2));
  p.body_length = static_cast<std::uint32_t>(get_le(bytes.data() + 10, 4));
  if (p.format_version == 0 || p.format_version > kFormatVersion) {
    error = "unsupported format version " + std::to_string(p.format_version);
    return std::nullopt;
  }
  if (p.body_length > kMaxHeaderBodyBytes) {
    error = "header length " + std::to_string(p.body_length) + " is implausible";
    return std::nullopt;
  }
  return p;
}

std::optional<LogHeader> decode_header(std::span<const std::uint8_t> bytes, std::string& error) {
  if (bytes.size() < kHeaderPreambleBytes + 4) {
    error = "header truncated";
    return std::nullopt;
  }
  const auto preamble = decode_preamble(bytes.first<kHeaderPreambleBytes>(), error);
  if (!preamble) return std::nullopt;
  if (bytes.size() != kHeaderPreambleBytes + preamble->body_length + 4) {
    error = "header truncated";
    return std::nullopt;
  }
  const std::size_t crc_at = bytes.size() - 4;
  if (crc32(bytes.first(crc_at)) != static_cast<std::uint32_t>(get_le(bytes.data() + crc_at, 4))) {
    error = "header CRC mismatch";
    return std::nullopt;
  }
  LogHeader h;
  h.format_version = preamble->format_version;
  Cursor c(bytes.subspan(kHeaderPreambleBytes, preamble->body_length));
  std::uint16_t count = 0;
  bool ok = c.str(h.navd_version) && c.i64(h.created_utc_ns) && c.str(h.config_text) && c.u16(count);
  for (std::uint16_t i = 0; ok && i < count; ++i) {
    SourceInfo s;
    ok = c.u16(s.id) && c.str(s.name) && c.str(s.kind) && c.str(s.protocol);
    if (ok) h.sources.push_back(std::move(s));
  }
  if (!ok) {
    error = "header fields overrun the header length";
    return std::nullopt;
  }
  return h;
}

RecordPreamble decode_record_preamble(std::span<const std::uint8_t, kRecordHeaderBytes> bytes) {
  RecordPreamble p;
  p.type = bytes[0];
  p.source = static_cast<std::uint16_t>(get_le(bytes.data() + 1, 2));
  p.t_mono_ns = static_cast<std::int64_t>(get_le(bytes.data() + 3, 8));
  p.payload_length = static_cast<std::uint32_t>(get_le(bytes.data() + 11, 4));
  return p;
}

}  // namespace navd::record
