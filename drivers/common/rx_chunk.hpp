// SPDX-License-Identifier: Apache-2.0
// RxChunk: a span of received bytes and the monotonic time it arrived.
// The transport stamps each completed read once with CLOCK_MONOTONIC
// (architecture.md: "Stamp at the I/O edge, once per completion"); every
// typed message parsed from the chunk carries the same `t_rx_ns`.
#pragma once

#include <cstdint>
#include <span>

namespace drivers {

/// Receive time stamp: nanoseconds on CLOCK_MONOTONIC.
using MonoTimeNs = std::int64_t;

struct RxChunk {
  std::span<const std::uint8_t> bytes;
  MonoTimeNs t_rx_ns = 0;
};

}  // namespace drivers
