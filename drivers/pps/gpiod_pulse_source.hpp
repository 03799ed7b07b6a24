// SPDX-License-Identifier: Apache-2.0
// PPS on a GPIO line via libgpiod 1.6 (Debian 12): rising-edge events on a
// configured chip/line. C API: gpiod_chip_open_by_name (or gpiod_chip_open for
// a path), gpiod_chip_get_line, gpiod_line_request_rising_edge_events,
// gpiod_line_event_get_fd, gpiod_line_event_read_fd. The v1 uAPI has no
// kernel sequence number, so the sequence is our count of edges read; the
// kernel queues only 16 events, so the fd must be serviced promptly.
#pragma once
#include <string>

#include "drivers/pps/pulse_source.hpp"

namespace drivers {

struct GpiodPulseOptions {
  std::string chip = "gpiochip0";  // name, or a /dev/gpiochipN path
  unsigned line = 0;               // line offset on the chip
  std::string consumer = "navd-pps";
  // Edge stamps are CLOCK_MONOTONIC on kernels >= 5.7; older kernels used
  // CLOCK_REALTIME. Configurable because it depends on the running kernel.
  PulseClock clock = PulseClock::monotonic;
};

PulseSourceOpen open_gpiod_pulse_source(const GpiodPulseOptions& opt);

}  // namespace drivers
