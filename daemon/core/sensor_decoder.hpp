// SPDX-License-Identifier: Apache-2.0
// The protocol-specific part of a SensorChannel (implementations in sensor_decoders.cpp).
#pragma once
#include <memory>
#include <string>

#include "daemon/core/sensor_channel.hpp"
#include "drivers/common/reject_counters.hpp"

namespace navd {

class SensorChannel::Decoder {
 public:
  virtual ~Decoder() = default;
  virtual void feed(const drivers::RxChunk& chunk) = 0;
  virtual void finish() = 0;
  virtual const drivers::RejectCounters& counters() const = 0;
  virtual void fill_time_sync(TimeSyncHealth&) const {}
  /// The state that times the next frames (the IMU clock model) for a recording's checkpoint;
  /// none for decoders whose frames stand alone.
  virtual void visit_state(nav::StateArchive&, const std::string& /*prefix*/) {}
};

/// nullptr for protocols without a byte stream (PPS). `ships`: the ship_pose sensor's samples
/// (filled by its decoder, read by the USBL's), shared like `utc`; null without one.
std::unique_ptr<SensorChannel::Decoder> make_decoder(SensorChannel& ch, const SensorOptions& s, const DaemonConfig& cfg,
                                                     UtcClock& utc, ShipPoseStore* ships);

}  // namespace navd
