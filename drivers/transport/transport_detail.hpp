// SPDX-License-Identifier: Apache-2.0
// What the serial, TCP and UDP transports share (internal to
// drivers/transport; included by their .cpp files only).
#pragma once
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <utility>

#include <boost/system/error_code.hpp>

#include "drivers/transport/rate_limited_log.hpp"
#include "drivers/transport/transport.hpp"

namespace drivers::transport_detail {

/// Counts a completed read of n bytes and hands it, with its stamp, to the sink.
inline void deliver(TransportStats& stats, const TransportHooks& hooks, const std::uint8_t* data,
                    std::size_t n, MonoTimeNs t_rx) {
  ++stats.chunks;
  stats.bytes += n;
  if (hooks.sink) hooks.sink(RxChunk{std::span<const std::uint8_t>(data, n), t_rx});
}

/// Counts a failure and logs "<name>: <what>: <error message>" (rate-limited).
inline void log_failure(TransportStats& stats, RateLimitedLog& log, const std::string& name,
                        const std::string& what, const boost::system::error_code& ec) {
  ++stats.failures;
  log(name + ": " + what + ": " + ec.message());
}

}  // namespace drivers::transport_detail
