// SPDX-License-Identifier: Apache-2.0
#include "drivers/nmea/sentence.hpp"

#include "drivers/common/hex.hpp"

namespace drivers::nmea {
namespace {

bool is_address_char(char c) noexcept {
  return (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
}

}  // namespace

RejectReason split_sentence(std::string_view line, ChecksumPolicy policy, Sentence& out) noexcept {
  out.field_count = 0;
  out.too_many_fields = false;
  out.had_checksum = false;
  if (line.size() > kMaxSentenceLength) return RejectReason::bad_length;
  if (line.size() < 2 || (line[0] != '$' && line[0] != '!')) return RejectReason::malformed;

  // Locate '*' (the last one; '*' is reserved and may not appear in fields).
  const std::size_t star = line.rfind('*');
  std::string_view body;
  if (star == std::string_view::npos) {
    if (policy == ChecksumPolicy::require) return RejectReason::missing_checksum;
    body = line.substr(1);
  } else {
    if (line.size() - star != 3) return RejectReason::malformed;
    const int hi = hex_value(line[star + 1]);
    const int lo = hex_value(line[star + 2]);
    if (hi < 0 || lo < 0) return RejectReason::malformed;
    body = line.substr(1, star - 1);
    // Printable ASCII only (checked before the checksum so binary noise that
    // happens to XOR right is still refused).
    for (char c : body)
      if (c < 0x20 || c > 0x7E || c == '*' || c == '$' || c == '!') return RejectReason::malformed;
    if (checksum(body) != static_cast<std::uint8_t>(hi * 16 + lo)) return RejectReason::bad_checksum;
    out.had_checksum = true;
  }
  if (!out.had_checksum)
    for (char c : body)
      if (c < 0x20 || c > 0x7E || c == '*' || c == '$' || c == '!') return RejectReason::malformed;

  out.raw = line;
  const std::size_t comma = body.find(',');
  const std::string_view address = body.substr(0, comma);
  if (address.size() < 2) return RejectReason::malformed;
  for (char c : address)
    if (!is_address_char(c)) return RejectReason::malformed;
  if (address[0] == 'P') {
    out.talker = address.substr(0, 1);
    out.formatter = address;
  } else {
    if (address.size() < 5) return RejectReason::malformed;
    out.talker = address.substr(0, 2);
    out.formatter = address.substr(2);
  }

  if (comma == std::string_view::npos) return RejectReason::none;
  std::string_view rest = body.substr(comma + 1);
  for (;;) {
    const std::size_t c = rest.find(',');
    if (out.field_count == kMaxFields) { out.too_many_fields = true; break; }
    out.fields[out.field_count++] = rest.substr(0, c);
    if (c == std::string_view::npos) break;
    rest = rest.substr(c + 1);
  }
  return RejectReason::none;
}

}  // namespace drivers::nmea
