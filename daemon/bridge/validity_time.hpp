// SPDX-License-Identifier: Apache-2.0
// What a bridge returns: the nav:: measurement, with t_valid still unset, plus a hint of how its
// time of validity is to be found. The bridges are pure and do not know the UTC <-> monotonic
// mapping; the sensor channel owns the clock model and turns the hint into m.t_valid with
// resolve_validity() (docs/daemon.md, "Time of validity": GNSS fixes from their UTC time through the mapping, the
// Water Linked DVL from its time_of_validity when its clock is trusted, every other sensor from
// its receive stamp minus a configured latency).
#pragma once
#include <cstdint>
#include <optional>
#include <utility>

#include "daemon/bridge/bridge_reject.hpp"
#include "nav/time.hpp"

namespace navd {

struct ValidityTime {
  enum class Source : std::uint8_t {
    rx_minus_latency,         ///< t_rx - latency_ns, the configured latency_s
    utc_time_of_day,          ///< utc_ns = ns since 00:00 UTC of an unknown day (NMEA hhmmss.ss)
    utc_unix,                 ///< utc_ns = Unix ns (Water Linked time_of_validity)
    rx_minus_sensor_latency,  ///< t_rx - latency_ns, latency measured by the sensor (WL tot - tov) + transport
  };
  Source source = Source::rx_minus_latency;
  std::int64_t t_rx_ns = 0;     ///< CLOCK_MONOTONIC receive stamp of the message
  /// rx-based sources: t_valid = t_rx_ns - latency_ns. UTC sources carry it too, as the best
  /// rx-based estimate: the fallback while the UTC mapping is unknown or the UTC is distrusted.
  std::int64_t latency_ns = 0;
  std::int64_t utc_ns = 0;      ///< UTC sources only (see Source)
  /// UTC sources: >= 0 means "trust the UTC only if, mapped to monotonic, it lies within this of
  /// the rx-based estimate" (DVL tov_policy auto: the DVL clock may not be synced); -1: trust it.
  std::int64_t max_utc_disagreement_ns = -1;

  bool is_utc() const { return source == Source::utc_time_of_day || source == Source::utc_unix; }
  /// t_rx_ns - latency_ns.
  nav::Time rx_based() const { return nav::Time{t_rx_ns - latency_ns}; }
};

const char* to_string(ValidityTime::Source s);

/// Receive-stamp hints. latency_s is rounded to the nearest ns.
ValidityTime rx_minus_latency(std::int64_t t_rx_ns, double latency_s);

struct ResolvedTime {
  nav::Time t;
  bool from_utc = false;       ///< t came through the UTC mapping
  bool utc_disagreed = false;  ///< a UTC time was present but refused by max_utc_disagreement_ns
};

/// The channel's last step. utc_as_mono_ns: w.utc_ns mapped to CLOCK_MONOTONIC ns by the clock
/// model (it resolves the day of a time-of-day), or nullopt when it has no mapping. Without a
/// mapping, or when the UTC disagrees, the rx-based estimate is used.
ResolvedTime resolve_validity(const ValidityTime& w, std::optional<std::int64_t> utc_as_mono_ns);

/// A measurement and the hint for its t_valid.
template <class M>
struct Bridged {
  M m;
  ValidityTime when;
};

/// A value or the reason there is none (reject != none exactly when !value).
template <class T>
struct BridgeResult {
  std::optional<T> value;
  BridgeReject reject = BridgeReject::none;

  static BridgeResult ok(T v) { return BridgeResult{std::move(v), BridgeReject::none}; }
  static BridgeResult refused(BridgeReject r) { return BridgeResult{std::nullopt, r}; }
  explicit operator bool() const { return value.has_value(); }
};

}  // namespace navd
