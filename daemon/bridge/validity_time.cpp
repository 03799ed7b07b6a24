// SPDX-License-Identifier: Apache-2.0
#include "daemon/bridge/validity_time.hpp"

#include <cmath>
#include <cstdlib>

namespace navd {

const char* to_string(ValidityTime::Source s) {
  switch (s) {
    case ValidityTime::Source::rx_minus_latency: return "rx_minus_latency";
    case ValidityTime::Source::utc_time_of_day: return "utc_time_of_day";
    case ValidityTime::Source::utc_unix: return "utc_unix";
    case ValidityTime::Source::rx_minus_sensor_latency: return "rx_minus_sensor_latency";
  }
  return "unknown";
}

ValidityTime rx_minus_latency(std::int64_t t_rx_ns, double latency_s) {
  ValidityTime w;
  w.source = ValidityTime::Source::rx_minus_latency;
  w.t_rx_ns = t_rx_ns;
  w.latency_ns = std::isfinite(latency_s) ? std::llround(latency_s * 1e9) : 0;
  return w;
}

ResolvedTime resolve_validity(const ValidityTime& w, std::optional<std::int64_t> utc_as_mono_ns) {
  ResolvedTime r{w.rx_based()};
  if (!w.is_utc() || !utc_as_mono_ns) return r;
  if (w.max_utc_disagreement_ns >= 0 && std::llabs(*utc_as_mono_ns - r.t.ns) > w.max_utc_disagreement_ns) {
    r.utc_disagreed = true;
    return r;
  }
  r.t = nav::Time{*utc_as_mono_ns};
  r.from_utc = true;
  return r;
}

}  // namespace navd
