// SPDX-License-Identifier: Apache-2.0
// The output latency, IMU bytes received -> NMEA handed to the sinks, in wall time: every sent
// chunk is added, and once a minute of vehicle time its percentiles and its split by stage are
// logged (docs/performance.md reads these lines) and started over.
#pragma once
#include <cstdint>

#include "daemon/app/time_base.hpp"
#include "daemon/core/latency_stats.hpp"
#include "daemon/core/latency_trace.hpp"
#include "daemon/core/nmea_chunk.hpp"

namespace navd {

class OutputLatencyLog {
 public:
  explicit OutputLatencyLog(const TimeBase& time) : time_(time) {}
  /// A chunk just handed to its sink (one without an IMU stamp or without bytes is not counted).
  void add(const NmeaChunk& c);

 private:
  const TimeBase& time_;
  LatencyStats latency_;
  LatencyTrace trace_;  // the same samples, stage by stage
  std::int64_t last_report_ns_ = 0;
};

}  // namespace navd
