// SPDX-License-Identifier: Apache-2.0
// Decoders from a split NMEA sentence to a typed message. Pure functions: no
// allocation, no state beyond the FieldCounters they count into.
//
// Policy (gpsd's too): a sentence whose checksum is right and whose type is
// known is decoded. Its optional fields are read one by one (FieldReader): a
// malformed or out-of-range one becomes absent and is counted in `issues`; an
// impossible position becomes absent, which makes the fix invalid (Rmc::valid
// false, has_fix(Gga) false) while the time and the other fields stay. Only
// these reject a sentence (return value other than none):
//   - fewer fields than the sentence's layout has (a truncated sentence):
//     malformed;
//   - an essential field that cannot be read: the time of day of GGA, RMC,
//     GST, ZDA and PASHR (empty is allowed: receivers without a fix send it
//     so), the RMC status letter, a VTG whose layout is none of the known
//     ones: malformed;
//   - a type we do not decode: unknown_sentence.
#pragma once

#include "drivers/common/frame_result.hpp"
#include "drivers/nmea/field_counters.hpp"
#include "drivers/nmea/messages.hpp"
#include "drivers/nmea/sentence.hpp"

namespace drivers::nmea {

/// Dispatches on the sentence formatter (any talker).
RejectReason decode(const Sentence& s, MonoTimeNs t_rx_ns, Message& out, FieldCounters& issues) noexcept;

RejectReason decode_gga(const Sentence& s, Gga& out, FieldCounters& issues) noexcept;
RejectReason decode_rmc(const Sentence& s, Rmc& out, FieldCounters& issues) noexcept;
RejectReason decode_gst(const Sentence& s, Gst& out, FieldCounters& issues) noexcept;
RejectReason decode_zda(const Sentence& s, Zda& out, FieldCounters& issues) noexcept;
RejectReason decode_vtg(const Sentence& s, Vtg& out, FieldCounters& issues) noexcept;
RejectReason decode_hdt(const Sentence& s, Hdt& out, FieldCounters& issues) noexcept;
RejectReason decode_dbt(const Sentence& s, Dbt& out, FieldCounters& issues) noexcept;
RejectReason decode_dpt(const Sentence& s, Dpt& out, FieldCounters& issues) noexcept;
RejectReason decode_pashr(const Sentence& s, Pashr& out, FieldCounters& issues) noexcept;

/// Helpers for other NMEA-style sensors ($PRVAT) that reject a sentence on a
/// bad field. Empty field -> nullopt, none; text that is not a decimal -> malformed.
RejectReason opt_decimal(std::string_view f, std::optional<double>& out) noexcept;
RejectReason opt_time(std::string_view f, std::optional<TimeOfDay>& out) noexcept;
/// Value (if any) must lie in [lo, hi], else implausible_value.
RejectReason check_range(const std::optional<double>& v, double lo, double hi) noexcept;

}  // namespace drivers::nmea
