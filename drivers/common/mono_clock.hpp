// SPDX-License-Identifier: Apache-2.0
// The receive-time clock of navd's drivers: CLOCK_MONOTONIC in ns, the clock
// every RxChunk::t_rx_ns is read from (rx_chunk.hpp).
#pragma once

#include "drivers/common/rx_chunk.hpp"

namespace drivers {

/// CLOCK_MONOTONIC now, in ns.
MonoTimeNs mono_now_ns() noexcept;

}  // namespace drivers
