// SPDX-License-Identifier: Apache-2.0
// The live sensors: for each enabled sensor of the configuration, its byte transport (serial,
// TCP, UDP) or PPS pulse reader feeding its SensorChannel on the I/O thread. Every chunk is
// recorded (when recording) before it is parsed; a transport's reopen is a stream break, told to
// the channel and recorded so that a replay drops the cut frame at the same point.
#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <boost/asio/io_context.hpp>

#include "daemon/app/time_base.hpp"
#include "daemon/bridge/ship_pose_store.hpp"
#include "daemon/clock/utc_clock.hpp"
#include "daemon/config/options.hpp"
#include "daemon/core/nav_input_sink.hpp"
#include "daemon/core/nav_thread.hpp"
#include "daemon/core/sensor_channel.hpp"
#include "daemon/record/async_recorder.hpp"
#include "daemon/state/health.hpp"
#include "drivers/pps/pulse_reader.hpp"
#include "drivers/transport/transport.hpp"

namespace navd {

class LiveSensors final : public NavInputSink {
 public:
  /// `warnings` collects what the crew should see (a PPS source that cannot be opened).
  LiveSensors(boost::asio::io_context& io, const DaemonConfig& cfg, const TimeBase& time, UtcClock& utc,
              NavThread& nav, record::AsyncRecorder& recorder, std::vector<std::string>& warnings);
  LiveSensors(const LiveSensors&) = delete;
  LiveSensors& operator=(const LiveSensors&) = delete;

  void open();
  void stop();
  /// Each channel's transport state (open, reconnecting, closed), from its transport.
  void track_transports();
  /// Each channel's health and its part of the time sync.
  void fill(DaemonHealth& h, std::int64_t now_ns);
  /// The UTC clock's and the channels' state at this instant (a recording's cut; the replay's
  /// channels read the same names, daemon/app/replay.cpp).
  void save_state(nav::NavigatorState& out);

  // NavInputSink (I/O thread): the channels' samples go to the navigation thread.
  bool push_imu(const ImuInput& in) override { return nav_.push_imu(in); }
  bool push_aiding(const AidingInput& in) override { return nav_.push_aiding(in); }

 private:
  /// One sensor's live plumbing: the byte transport (or pulse reader) feeding its channel.
  struct Sensor {
    std::unique_ptr<SensorChannel> channel;
    std::shared_ptr<drivers::Transport> transport;
    std::function<bool()> is_up;
    std::shared_ptr<drivers::PulseReader> pulses;
    std::uint64_t opens_seen = 0;
  };
  void open_byte_sensor(std::size_t i);
  void open_pulse_sensor(std::size_t i);
  void on_pps_edge(std::size_t sensor, std::int64_t nav_ns);
  void on_transport_open(std::size_t sensor, std::uint64_t opens);

  boost::asio::io_context& io_;
  const DaemonConfig& cfg_;
  const TimeBase& time_;
  UtcClock& utc_;
  NavThread& nav_;
  record::AsyncRecorder& recorder_;
  std::vector<std::string>& warnings_;
  ShipPoseStore ship_poses_;  // the ship_pose sensor's samples, for the USBL's ship-relative fixes
  std::vector<Sensor> sensors_;
};

}  // namespace navd
