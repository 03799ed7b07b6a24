// SPDX-License-Identifier: Apache-2.0
// Pulse-per-second edge sources behind one small interface: a readable fd
// plus a non-blocking read() -> {time, clock, sequence}. The clock is always
// explicit: libgpiod edge stamps are CLOCK_MONOTONIC (kernel >= 5.7), kernel
// PPS (/dev/ppsN, RFC 2783) stamps are CLOCK_REALTIME; they are never mixed
// silently (shared docs/protocols.md, "Time: PPS over GPIO"). Which GNSS
// second an edge belongs to is the clock model's decision, not ours.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>

namespace drivers {

enum class PulseClock : std::uint8_t { monotonic, realtime };
const char* to_string(PulseClock c) noexcept;

struct PulseEdge {
  std::int64_t time_ns = 0;  // on `clock`
  PulseClock clock = PulseClock::monotonic;
  std::uint64_t sequence = 0;  // source's own counter (kernel PPS) or ours (GPIO)
};

class PulseSource {
 public:
  virtual ~PulseSource() = default;
  /// Becomes readable when an edge may be available. Owned by the source.
  virtual int fd() const = 0;
  /// Non-blocking: the next pending edge, nothing (no edge, ec clear), or an error in ec.
  virtual std::optional<PulseEdge> read(std::error_code& ec) = 0;
  virtual std::string_view name() const = 0;
  virtual PulseClock clock() const = 0;
};

/// Result of opening a source: either a source or a human-readable error.
struct PulseSourceOpen {
  std::unique_ptr<PulseSource> source;
  std::string error;  // "<what>: <why>" when source is null
};

}  // namespace drivers
