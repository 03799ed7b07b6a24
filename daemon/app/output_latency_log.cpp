// SPDX-License-Identifier: Apache-2.0
#include "daemon/app/output_latency_log.hpp"

#include "daemon/log/log.hpp"

namespace navd {

void OutputLatencyLog::add(const NmeaChunk& c) {
  if (c.imu_t_rx_ns <= 0 || c.length == 0) return;
  const std::int64_t now = time_.now(), total_ns = time_.to_wall_duration(now - c.imu_t_rx_ns);
  latency_.add(total_ns);
  trace_.add(total_ns, c.stamps, trace_clock_ns());
  if (now - last_report_ns_ <= static_cast<std::int64_t>(60e9 * time_.scale())) return;
  const LatencySummary l = latency_.summary();
  if (last_report_ns_ != 0) {
    log::info("output latency (IMU bytes -> NMEA sent) over {} samples: p50 {:.0f} us, p99 {:.0f} us, max {:.0f} us",
              l.count, l.p50_us, l.p99_us, l.max_us);
    log::info("output latency by stage: {}", trace_.summary());
  }
  latency_.reset();
  trace_.reset();
  last_report_ns_ = now;
}

}  // namespace navd
