// SPDX-License-Identifier: Apache-2.0
// A drivers:: PPS edge as the log stores it (the clock named explicitly, never mixed).
#pragma once
#include "daemon/record/log_format.hpp"
#include "drivers/pps/pulse_source.hpp"

namespace navd::record {

inline PpsPayload to_pps_payload(const drivers::PulseEdge& edge) {
  return PpsPayload{edge.time_ns,
                    edge.clock == drivers::PulseClock::realtime ? PpsClock::realtime : PpsClock::monotonic,
                    edge.sequence};
}

}  // namespace navd::record
