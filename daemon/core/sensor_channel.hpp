// SPDX-License-Identifier: Apache-2.0
// One sensor's path from bytes to the navigation thread: parser (by protocol) -> clock model
// -> bridge (drivers:: message -> nav:: measurement) -> queue. The live daemon feeds it the
// transport's chunks; the replay feeds it the recorded chunks, so both run the same code.
// Runs on the I/O thread (or the replay's one thread). Counts everything it refuses.
#pragma once
#include <array>
#include <cstdint>
#include <memory>

#include "daemon/bridge/bridge_reject.hpp"
#include "daemon/clock/utc_clock.hpp"
#include "daemon/config/options.hpp"
#include "daemon/state/health.hpp"
#include "daemon/core/nav_input_sink.hpp"
#include "drivers/common/rx_chunk.hpp"
#include "nav/navigator_state.hpp"

namespace navd {

class ShipPoseStore;

class SensorChannel {
 public:
  /// `utc` is shared by every channel (GNSS sentences label it, the others read it); so is
  /// `ships` (the ship_pose sensor fills it, the USBL reads it; null: no moving ship).
  SensorChannel(SensorIndex index, const SensorOptions& sensor, const DaemonConfig& cfg, UtcClock& utc,
                NavInputSink& sink, ShipPoseStore* ships = nullptr);
  ~SensorChannel();
  SensorChannel(const SensorChannel&) = delete;
  SensorChannel& operator=(const SensorChannel&) = delete;

  /// A chunk of bytes, stamped on the nav time base.
  void on_chunk(const drivers::RxChunk& chunk);
  /// A pulse (PPS sensors: an edge instead of bytes), on the nav time base.
  void on_edge(std::int64_t t_ns) {
    ++messages_;
    last_rx_ns_ = last_good_rx_ns_ = t_ns;
    have_good_ = true;
  }
  /// End of a byte stream (replay end, transport reopened): a partial frame is counted.
  void on_stream_break();

  void set_transport_state(TransportState s) { state_ = s; }
  void add_reopen() { ++reopens_; }
  /// Recomputes the rate and age at `now_ns` (nav time base) and fills `h`.
  void fill(SensorHealth& h, std::int64_t now_ns);

  const SensorOptions& options() const { return sensor_; }
  SensorIndex index() const { return index_; }
  /// The IMU clock's part of the time-sync health (IMU channels only).
  void fill_time_sync(TimeSyncHealth& h) const;
  /// The decoder's state that times later frames (the IMU clock model), both ways, for a
  /// recording's checkpoint (daemon/app/state_marker.hpp); names begin with `prefix`.
  void visit_state(nav::StateArchive& a, const std::string& prefix);

  // Called by the protocol decoders (sensor_decoders.cpp).
  void emit_imu(const ImuInput& in);
  void emit_aiding(const AidingInput& in);
  void count_good() { ++messages_; }
  void count_reject(BridgeReject r) { ++bridge_rejects_[static_cast<std::size_t>(r)]; }
  std::int64_t last_chunk_rx_ns() const { return last_rx_ns_; }

  class Decoder;  // per protocol (sensor_decoders.cpp)

 private:
  SensorIndex index_;
  SensorOptions sensor_;
  const UtcClock& utc_;
  NavInputSink& sink_;
  std::unique_ptr<Decoder> decoder_;
  TransportState state_ = TransportState::closed;
  std::uint64_t messages_ = 0, bytes_ = 0, reopens_ = 0, overflows_ = 0;
  std::array<std::uint64_t, kBridgeRejectCount> bridge_rejects_{};
  std::int64_t last_rx_ns_ = 0;
  std::int64_t last_good_rx_ns_ = 0;
  bool have_good_ = false;
  std::uint64_t messages_at_rate_ = 0;
  std::int64_t rate_since_ns_ = 0;
  double rate_hz_ = 0.0;
  struct DvlReport {
    double altitude_m = -1.0;
    bool bottom_lock = false;
  } dvl_report_;  ///< the last DVL velocity's altitude and validity, for the health
};

}  // namespace navd
