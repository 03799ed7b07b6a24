// SPDX-License-Identifier: Apache-2.0
#include "daemon/app/live_sensors.hpp"

#include <time.h>

#include "daemon/log/log.hpp"
#include "daemon/record/log_format.hpp"
#include "daemon/record/pps_payload.hpp"
#include "drivers/pps/gpiod_pulse_source.hpp"
#include "drivers/pps/kernel_pps_source.hpp"
#include "drivers/transport/serial_transport.hpp"
#include "drivers/transport/tcp_client_transport.hpp"
#include "drivers/transport/udp_receiver_transport.hpp"

namespace navd {

namespace {

std::int64_t realtime_minus_mono_ns() {
  timespec rt{}, mono{};
  clock_gettime(CLOCK_REALTIME, &rt);
  clock_gettime(CLOCK_MONOTONIC, &mono);
  return (rt.tv_sec - mono.tv_sec) * 1'000'000'000LL + (rt.tv_nsec - mono.tv_nsec);
}

/// The drivers' transports name themselves in their lines ("imu: opened /dev/ttyUSB0"): info
/// level, rate-limited by the transport itself.
drivers::LogFn transport_log() {
  return [](std::string_view line) { log::info("{}", line); };
}

}  // namespace

LiveSensors::LiveSensors(boost::asio::io_context& io, const DaemonConfig& cfg, const TimeBase& time, UtcClock& utc,
                         NavThread& nav, record::AsyncRecorder& recorder, std::vector<std::string>& warnings)
    : io_(io), cfg_(cfg), time_(time), utc_(utc), nav_(nav), recorder_(recorder), warnings_(warnings) {}

void LiveSensors::open() {
  sensors_.resize(cfg_.sensors.size());
  for (std::size_t i = 0; i < cfg_.sensors.size(); ++i) {
    const SensorOptions& s = cfg_.sensors[i];
    if (!s.enabled) continue;
    sensors_[i].channel =
        std::make_unique<SensorChannel>(static_cast<SensorIndex>(i), s, cfg_, utc_, *this, &ship_poses_);
    if (s.kind == SensorKind::pps && s.protocol != Protocol::sim_pps)
      open_pulse_sensor(i);
    else
      open_byte_sensor(i);
  }
}

void LiveSensors::open_byte_sensor(std::size_t i) {
  const SensorOptions& s = cfg_.sensors[i];
  Sensor& ls = sensors_[i];
  drivers::TransportHooks hooks;
  hooks.log = transport_log();
  hooks.clock = [this] { return time_.now(); };
  const bool sim_pps = s.protocol == Protocol::sim_pps;
  hooks.sink = [this, i, sim_pps](const drivers::RxChunk& c) {
    if (sim_pps) {
      // One datagram = one edge, stamped on receipt (the simulator's stand-in for a GPIO edge).
      on_pps_edge(i, c.t_rx_ns);
      return;
    }
    if (recorder_.recording()) recorder_.write_chunk(static_cast<std::uint16_t>(i), c.t_rx_ns, c.bytes);
    sensors_[i].channel->on_chunk(c);
    nav_.wake();
  };
  hooks.on_open = [this, i](std::uint64_t opens) { on_transport_open(i, opens); };
  // The back-off is configured in the vehicle's seconds; under a simulation time scale the wall-clock
  // timers run that much faster, so a reconnect takes the same simulated time at any speed.
  const drivers::BackoffOptions backoff{time_.wall_ms(s.transport.reconnect_initial_s), time_.wall_ms(s.transport.reconnect_max_s)};
  switch (s.transport.kind) {
    case TransportKind::serial: {
      auto t = std::make_shared<drivers::SerialTransport>(
          io_, drivers::SerialOptions{s.name, s.transport.device, s.transport.baud, backoff}, hooks);
      ls.is_up = [t] { return t->is_open(); };
      ls.transport = t;
      break;
    }
    case TransportKind::tcp_client: {
      auto t = std::make_shared<drivers::TcpClientTransport>(
          io_, drivers::TcpClientOptions{s.name, s.transport.host, std::to_string(s.transport.port), std::chrono::milliseconds(3000), backoff}, hooks);
      ls.is_up = [t] { return t->is_connected(); };
      ls.transport = t;
      break;
    }
    case TransportKind::udp: {
      const std::string bind = s.transport.host.empty() ? "0.0.0.0" : s.transport.host;
      auto t = std::make_shared<drivers::UdpReceiverTransport>(
          io_, drivers::UdpReceiverOptions{s.name, bind, s.transport.port, backoff}, hooks);
      ls.is_up = [t] { return t->stats().opens > 0; };
      ls.transport = t;
      break;
    }
    case TransportKind::gpiod:
    case TransportKind::kernel_pps: return;  // not a byte transport (the config refuses this pairing)
  }
  ls.transport->start();
}

void LiveSensors::open_pulse_sensor(std::size_t i) {
  const SensorOptions& s = cfg_.sensors[i];
  drivers::PulseSourceOpen opened;
  if (s.protocol == Protocol::gpiod) {
    drivers::GpiodPulseOptions o;
    o.chip = s.transport.gpio_chip;
    o.line = s.transport.gpio_line;
    opened = drivers::open_gpiod_pulse_source(o);
  } else {
    drivers::KernelPpsOptions o;
    o.device = s.transport.device;
    opened = drivers::open_kernel_pps_source(o);
  }
  if (!opened.source) {
    // No pulse: navd runs on GNSS sentence time (a worse sync state, reported), never down.
    log::error("{}: cannot open the PPS source: {}; time sync falls back to GNSS sentence time", s.name, opened.error);
    warnings_.push_back(s.name + ": PPS unavailable (" + opened.error + ")");
    return;
  }
  auto reader = std::make_shared<drivers::PulseReader>(
      io_, std::move(opened.source),
      [this, i](const drivers::PulseEdge& e) {
        const bool rt = e.clock == drivers::PulseClock::realtime;
        const std::int64_t mono = rt ? e.time_ns - realtime_minus_mono_ns() : e.time_ns;
        on_pps_edge(i, time_.from_mono(mono));
      },
      transport_log());
  sensors_[i].pulses = reader;
  reader->start();
}

void LiveSensors::on_pps_edge(std::size_t sensor, std::int64_t nav_ns) {
  utc_.on_pps_edge(nav_ns);
  Sensor& ls = sensors_[sensor];
  if (ls.channel) ls.channel->on_edge(nav_ns);
  if (recorder_.recording()) {
    record::PpsPayload p;
    p.time_ns = nav_ns;  // the edge on the nav time base: what the clock model was given
    p.clock = record::PpsClock::monotonic;
    recorder_.write_pps(static_cast<std::uint16_t>(sensor), nav_ns, p);
  }
}

void LiveSensors::on_transport_open(std::size_t sensor, std::uint64_t opens) {
  Sensor& ls = sensors_[sensor];
  if (ls.channel && ls.opens_seen > 0) {
    // A reopen, told by the transport before the first new byte: the frame cut by the loss is
    // dropped now, and the break is recorded so that a replay drops it at the same point.
    ls.channel->add_reopen();
    ls.channel->on_stream_break();
    if (recorder_.recording())
      recorder_.write_marker(static_cast<std::uint16_t>(sensor), time_.now(), record::kStreamBreakMarker);
  }
  ls.opens_seen = opens;
}

void LiveSensors::track_transports() {
  for (Sensor& ls : sensors_) {
    if (!ls.channel) continue;
    if (!ls.transport) {
      ls.channel->set_transport_state(ls.pulses ? TransportState::open : TransportState::closed);
      continue;
    }
    const std::uint64_t opens = ls.transport->stats().opens;  // reopens: on_transport_open()
    ls.channel->set_transport_state(ls.is_up() ? TransportState::open
                                               : (opens > 0 ? TransportState::reconnecting : TransportState::closed));
  }
}

void LiveSensors::save_state(nav::NavigatorState& out) {
  out = nav::NavigatorState{};
  nav::StateWriter w(out);
  utc_.visit_state(w, "utc.");
  for (std::size_t i = 0; i < sensors_.size(); ++i)
    if (sensors_[i].channel) sensors_[i].channel->visit_state(w, "channel." + std::to_string(i) + ".");
}

void LiveSensors::fill(DaemonHealth& h, std::int64_t now_ns) {
  for (Sensor& ls : sensors_) {
    if (!ls.channel) continue;
    SensorHealth sh;
    ls.channel->fill(sh, now_ns);
    ls.channel->fill_time_sync(h.time_sync);
    h.sensors.push_back(std::move(sh));
  }
}

void LiveSensors::stop() {
  for (Sensor& ls : sensors_) {
    if (ls.transport) ls.transport->stop();
    if (ls.pulses) ls.pulses->stop();
  }
}

}  // namespace navd
