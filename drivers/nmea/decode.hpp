// Decoders from a split NMEA sentence to a typed message. Pure functions:
// no allocation, no state. Each returns RejectReason::none and fills `out`, or
// the reason the sentence was refused (malformed, implausible_value,
// unknown_sentence).
#pragma once

#include "drivers/common/frame_result.hpp"
#include "drivers/nmea/messages.hpp"
#include "drivers/nmea/sentence.hpp"

namespace drivers::nmea {

/// Dispatches on the sentence formatter (any talker).
RejectReason decode(const Sentence& s, MonoTimeNs t_rx_ns, Message& out) noexcept;

RejectReason decode_gga(const Sentence& s, Gga& out) noexcept;
RejectReason decode_rmc(const Sentence& s, Rmc& out) noexcept;
RejectReason decode_gst(const Sentence& s, Gst& out) noexcept;
RejectReason decode_zda(const Sentence& s, Zda& out) noexcept;
RejectReason decode_vtg(const Sentence& s, Vtg& out) noexcept;
RejectReason decode_hdt(const Sentence& s, Hdt& out) noexcept;
RejectReason decode_dbt(const Sentence& s, Dbt& out) noexcept;
RejectReason decode_dpt(const Sentence& s, Dpt& out) noexcept;
RejectReason decode_pashr(const Sentence& s, Pashr& out) noexcept;

/// Helpers shared by the decoders (and by other NMEA-style sensors).
/// Empty field -> nullopt, none; text that is not a decimal -> malformed.
RejectReason opt_decimal(std::string_view f, std::optional<double>& out) noexcept;
RejectReason opt_uint(std::string_view f, std::optional<std::uint32_t>& out) noexcept;
RejectReason opt_time(std::string_view f, std::optional<TimeOfDay>& out) noexcept;
/// Value (if any) must lie in [lo, hi], else implausible_value.
RejectReason check_range(const std::optional<double>& v, double lo, double hi) noexcept;
/// Lat/lon fields (value, hemisphere, value, hemisphere); all empty -> nullopt.
RejectReason opt_position(std::string_view lat, std::string_view ns, std::string_view lon,
                          std::string_view ew, std::optional<LatLon>& out) noexcept;


}  // namespace drivers::nmea
