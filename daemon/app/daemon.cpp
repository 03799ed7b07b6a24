// SPDX-License-Identifier: Apache-2.0
#include "daemon/app/daemon.hpp"

#include <boost/asio/io_context.hpp>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "daemon/app/calibration_persistence.hpp"
#include "daemon/app/calibration_resume.hpp"
#include "daemon/app/command_router.hpp"
#include "daemon/app/daemon_signals.hpp"
#include "daemon/app/live_sensors.hpp"
#include "daemon/app/nav_event_wait.hpp"
#include "daemon/app/nmea_outputs.hpp"
#include "daemon/app/output_latency_log.hpp"
#include "daemon/app/position_wait_warning.hpp"
#include "daemon/app/recording_control.hpp"
#include "daemon/app/repeating_timer.hpp"
#include "daemon/app/status_line.hpp"
#include "daemon/app/stored_calibration.hpp"
#include "daemon/app/time_base.hpp"
#include "daemon/app/version.hpp"
#include "daemon/clock/utc_clock.hpp"
#include "daemon/control/calibration_history.hpp"
#include "daemon/control/control_handler.hpp"
#include "daemon/control/control_server.hpp"
#include "daemon/control/status_builder.hpp"
#include "daemon/core/memory_lock.hpp"
#include "daemon/core/nav_thread.hpp"
#include "daemon/log/log.hpp"
#include "daemon/notify/nav_watchdog.hpp"
#include "daemon/notify/notifier.hpp"
#include "daemon/record/async_recorder.hpp"
#include "daemon/record/calibration_saver.hpp"

namespace navd {

namespace {

using namespace std::chrono_literals;

/// Wires the parts together and answers the control socket; each part does its own job.
class Daemon final : public ControlHandler {
 public:
  Daemon(const DaemonConfig& cfg, StartCalibration start)
      : cfg_(cfg),
        time_(cfg.time_scale),
        utc_(cfg.clock),
        start_(std::move(start)),
        nav_(cfg, start_.stored.current.calibration, [](const std::string& w) { log::warn("{}", w); }),
        control_(io_, cfg.control, *this),
        recorder_(cfg.recording, [this] { return utc_now_ns().value_or(0); }),
        history_(cfg.control.history_period_s),
        sensors_(io_, cfg_, time_, utc_, nav_, recorder_, warnings_),
        outputs_(io_, cfg_, warnings_),
        recording_(io_, cfg_, time_, recorder_, nav_, start_, [this] { return utc_now_ns(); }),
        persistence_(io_, time_, start_, saver_, [this] { return utc_now_ns(); }),
        commands_(time_, nav_, recording_, persistence_),
        signals_(io_, [this] { reload(); }, [this] { shutdown(); }),
        fast_timer_(io_),
        telemetry_timer_(io_),
        slow_timer_(io_),
        nav_events_(io_),
        latency_log_(time_),
        watchdog_(io_, [this] { return nav_.heartbeat(); },
                  [] { log::error("navigation thread stalled: watchdog pings withheld"); }),
        position_wait_(cfg.start.wait_for_position_s),
        resumer_(cfg) {
    recording_.set_channel_state([this](nav::NavigatorState& st) { sensors_.save_state(st); });
  }

  int run();

  // ControlHandler (I/O thread)
  protocol::Status status() override {
    sensors_.track_transports();
    return build_status(nav_.snapshot(), health());
  }
  protocol::History history() override { return history_.history(); }
  void command(const protocol::Request& request, const PeerInfo& peer, ReplyCallback done) override {
    commands_.command(request, peer, std::move(done));
  }

 private:
  std::optional<std::int64_t> utc_now_ns() const { return utc_.utc_from_mono(time_.now()); }
  void log_start_calibration() const;
  void resume_checkpoint();
  void start_control();
  void start_timers();
  void on_nav_output();
  void on_telemetry();
  void on_second();
  DaemonHealth health();
  void reload();
  void shutdown();

  DaemonConfig cfg_;
  boost::asio::io_context io_;
  TimeBase time_;
  UtcClock utc_;
  StartCalibration start_;
  NavThread nav_;
  ControlServer control_;
  record::AsyncRecorder recorder_;  // its disk I/O on its own thread: this one stamps the bytes
  record::CalibrationSaver saver_;   // likewise the store's fsyncs; after io_: posts to it
  CalibrationHistory history_;
  std::vector<std::string> warnings_;  // the daemon's own, for the crew
  LiveSensors sensors_;
  NmeaOutputs outputs_;
  RecordingControl recording_;
  CalibrationPersistence persistence_;
  CommandRouter commands_;
  DaemonSignals signals_;
  RepeatingTimer fast_timer_, telemetry_timer_, slow_timer_;
  NavEventWait nav_events_;
  OutputLatencyLog latency_log_;
  notify::NavWatchdog watchdog_;
  PositionWaitWarning position_wait_;
  CalibrationResumer resumer_;
  StatusLine status_line_;
  std::int64_t started_ns_ = 0;
  bool stopping_ = false;
};

void Daemon::on_nav_output() {
  if (nav_.poll_snapshot()) resumer_.observe(nav_.snapshot());
  NmeaChunk c;
  while (nav_.pop_nmea(c))
    if (outputs_.send(c)) latency_log_.add(c);
  EngineReply r;
  while (nav_.pop_reply(r))
    if (!resumer_.on_reply(r)) commands_.on_reply(r);
}

void Daemon::on_telemetry() {
  const NavSnapshot& s = nav_.snapshot();
  history_.observe(s);
  recording_.update_prologue(s);
  if (control_.subscribers() > 0) control_.publish_telemetry(build_status(s, health()));
}

void Daemon::on_second() {
  status_line_.update(nav_.snapshot());
  recording_.flush();
  sensors_.track_transports();
  position_wait_.update(nav_.snapshot().has_position, static_cast<double>(time_.now() - started_ns_) * 1e-9, warnings_);
  resumer_.tick(nav_.snapshot(), static_cast<double>(time_.now()) * 1e-9, history_);
  outputs_.report_lost(nav_.nmea_overflows());
}

DaemonHealth Daemon::health() {
  DaemonHealth h;
  const std::int64_t now = time_.now();
  sensors_.fill(h, now);
  utc_.fill(h.time_sync, now);
  outputs_.fill(h);
  recording_.fill(h.recording);
  persistence_.fill(h.store);
  h.reply_overflows = nav_.reply_overflows();
  h.warnings = warnings_;
  h.uptime_s = static_cast<double>(now - started_ns_) * 1e-9;
  h.utc_unix_ns = utc_now_ns().value_or(0);
  return h;
}

void Daemon::reload() {
  log::info("SIGHUP: reopening outputs{}", recording_.recording() ? " and starting a new recording file" : "");
  outputs_.reopen();
  recording_.new_file();
}

void Daemon::shutdown() {
  if (stopping_) return;
  stopping_ = true;
  notify::stopping();
  log::info("stopping");
  sensors_.stop();
  outputs_.stop();
  control_.stop();
  fast_timer_.stop();
  nav_events_.stop();
  telemetry_timer_.stop();
  slow_timer_.stop();
  watchdog_.stop();
  signals_.stop();
  recording_.close();
  nav_.stop();
  io_.stop();
}

void Daemon::log_start_calibration() const {
  if (!start_.loaded)
    log::warn("NO STORED DVL CALIBRATION ({}): starting with the zero calibration and the uncalibrated prior sigma "
              "({} deg, {} scale factor); calibrate before relying on the DVL",
              start_.message, cfg_.uncalibrated_prior.sigma_misalignment_rad.x() * nav::kRadToDeg,
              cfg_.uncalibrated_prior.sigma_scale_factor);
  else
    log::info("stored DVL calibration: {}", start_.message);
}

void Daemon::resume_checkpoint() {
  std::optional<EngineCommand> resume = resumer_.startup_command(commands_.next_id(), nav::Time{time_.now()});
  if (!resume) return;
  if (nav_.push_command(*resume).result != NavThread::CommandPush::queued)
    log::warn("calibration checkpoint not resumed: navigation thread busy at start");
  else if (std::optional<protocol::History> h = resumer_.take_restored_history())
    history_.restore(std::move(*h));  // the plots from before the restart, for the resumed calibration
  nav_.wake();
}

void Daemon::start_control() {
  const ControlStartResult cs = control_.start();
  for (const std::string& w : cs.warnings) log::warn("control socket: {}", w);
  if (!cs.ok) {
    log::error("control socket {}: {} (navigation continues without it)", cfg_.control.socket_path, cs.error);
    warnings_.push_back("control socket unavailable: " + cs.error);
  }
}

void Daemon::start_timers() {
  nav_events_.start(nav_, [this] { on_nav_output(); });
  fast_timer_.start(100ms, [this] { on_nav_output(); });  // a fallback for the eventfd (the only path without one)
  const double rate_hz = cfg_.control.telemetry_rate_hz > 0 ? cfg_.control.telemetry_rate_hz : 10.0;
  telemetry_timer_.start(std::chrono::microseconds(static_cast<long>(1e6 / rate_hz)), [this] { on_telemetry(); });
  slow_timer_.start(1s, [this] { on_second(); });
}

int Daemon::run() {
  started_ns_ = time_.now();
  log_start_calibration();
  nav_.start();
  resume_checkpoint();
  sensors_.open();
  outputs_.start();
  start_control();
  if (cfg_.recording.start_on_boot) recording_.start();
  signals_.start();
  start_timers();
  watchdog_.start();  // only while the navigation thread turns: a stuck one stops the pings
  notify::ready();
  notify::status("started: waiting for sensors");
  log::info("navd {} running: {} sensors, {} outputs, control socket {}", kNavdVersion, cfg_.sensors.size(),
            outputs_.size(), cfg_.control.socket_path);
  io_.run();
  return 0;
}

}  // namespace

int run_daemon(const DaemonConfig& cfg) {
  if (cfg.realtime.lock_memory)
    if (const std::string w = lock_memory(); !w.empty()) log::warn("{}", w);
  std::error_code ec;
  std::filesystem::create_directories(cfg.state_directory, ec);
  if (ec) log::error("state directory {}: {}", cfg.state_directory, ec.message());
  StartCalibration start = load_start_calibration(cfg);
  auto d = std::make_unique<Daemon>(cfg, std::move(start));
  return d->run();
}

}  // namespace navd
