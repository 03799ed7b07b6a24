// SPDX-License-Identifier: Apache-2.0
#include "sim/emulate/emulator.hpp"

#include <grp.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "sim/emulate/control_fifo.hpp"
#include "sim/emulate/dive_wire.hpp"
#include "sim/emulate/dvl_tcp_server.hpp"
#include "sim/emulate/fault_injector.hpp"
#include "sim/emulate/moored_truth.hpp"
#include "sim/emulate/navd_config_writer.hpp"
#include "sim/emulate/playlist.hpp"
#include "sim/emulate/pps_sender.hpp"
#include "sim/emulate/pty_port.hpp"
#include "sim/emulate/realistic_vehicle.hpp"
#include "sim/emulate/sim_clock.hpp"
#include "sim/emulate/truth_files.hpp"
#include "sim/emulate/udp_sender.hpp"
#include "sim/sensor_streams.hpp"
#include "sim/wire_export.hpp"
#include "sim/wire_messages.hpp"

namespace sim::emulate {

namespace {

namespace fs = std::filesystem;

constexpr std::int64_t kServiceEveryNs = 5'000'000;      // accept DVL clients, drain ptys
constexpr std::int64_t kFlushEveryNs = 1'000'000'000;    // truth.csv
constexpr std::int64_t kProgressEveryNs = 10'000'000'000;
constexpr std::int64_t kUtcStartNs = kDefaultWireUtcStartNs;

std::atomic<bool> g_stop{false};

extern "C" void on_stop_signal(int) { g_stop.store(true); }

void install_signal_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: the sleep returns EINTR and the loop sees the flag
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  signal(SIGPIPE, SIG_IGN);
}

std::string make_run_dir(const std::string& requested) {
  std::string dir = requested;
  if (dir.empty()) {
    std::string templ = "/tmp/navsim-emulate.XXXXXX";
    if (!::mkdtemp(templ.data())) throw std::runtime_error("navsim emulate: cannot create a run directory in /tmp");
    dir = templ;
  }
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) throw std::runtime_error("navsim emulate: --run-dir " + dir + ": cannot create it");
  dir = fs::absolute(dir).lexically_normal().string();
  if (dir.size() > 1 && dir.back() == '/') dir.pop_back();
  for (const char* sub : {"state", "recordings"}) fs::create_directories(dir + "/" + sub);
  return dir;
}

std::string primary_group_name() {
  const group* g = ::getgrgid(::getgid());
  return g ? g->gr_name : "";
}

void write_file_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "w");
  if (!f) throw std::runtime_error("navsim emulate: cannot write " + tmp);
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  if (std::fclose(f) != 0 || !ok || std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error("navsim emulate: cannot write " + path);
}

const char* phase_at(double t_s, double moored_s, double trajectory_end_s) {
  if (t_s < moored_s) return "moored";
  return t_s < trajectory_end_s ? "trajectory" : "at rest";
}

/// Everything the emulation plays, computed before anything is opened.
struct Plan {
  Plan(Scenario scenario, const EmulateOptions& opt);

  Scenario sc;
  Truth truth;
  SensorStreams st;
  EmulatedLatencies lat;
  Playlist play;
  drivers::KvhConfig kvh;
  double end_s = 0.0;             ///< the schedule's last simulated instant
  double trajectory_end_s = 0.0;  ///< where the hold at rest begins
};

Scenario emulated_scenario(const EmulateOptions& opt) {
  // Without --scenario: the realistic vehicle (a real vehicle's errors, navd told what a user knows).
  const std::string realistic = kRealisticVehicleToml;
  return build_scenario(opt.scenario, &realistic, kRealisticVehicleName);
}

Truth announced_truth(const Scenario& sc, const EmulateOptions& opt) {
  std::fprintf(stderr, "navsim emulate: generating %s (seed %llu, %.0f s moored)...\n", sc.trajectory.name.c_str(),
               static_cast<unsigned long long>(sc.seed), opt.moored_s);
  return make_emulated_truth(sc, opt.moored_s, opt.hold_after_s);
}

Plan::Plan(Scenario scenario, const EmulateOptions& opt)
    : sc(std::move(scenario)),
      truth(announced_truth(sc, opt)),
      st(generate_streams(sc, truth)),
      play(build_playlist(sc, truth, st, lat, opt.truth_rate_hz, kUtcStartNs)),
      kvh(wire_kvh_config(st)),
      end_s(static_cast<double>(play.end_ns) * 1e-9),
      trajectory_end_s(truth.duration_s() - opt.hold_after_s) {}

/// The emulated vehicle's transports, opened in this order (each may pick a free port).
struct Sensors {
  Sensors(const std::string& dir, const EmulateOptions& opt, const SensorStreams& st)
      : imu(dir + "/imu"),
        gnss(dir + "/gnss"),
        depth(dir + "/depth"),
        dvl(opt.dvl_port),
        pps(opt.pps_port != 0 ? opt.pps_port : free_port(true)),
        // The dive's sensors, when the scenario has them: the topside's USBL fixes over UDP,
        // the sound-velocity sensor on DIR/svs.
        usbl(st.usbl.empty() ? nullptr : std::make_unique<UdpSender>(free_port(true), "USBL")),
        svs(st.sound_speed.empty() ? nullptr : std::make_unique<PtyPort>(dir + "/svs")),
        nmea_port(opt.nmea_port != 0 ? opt.nmea_port : free_port(false)) {}

  PtyPort imu, gnss, depth;
  DvlTcpServer dvl;
  PpsSender pps;
  std::unique_ptr<UdpSender> usbl;
  std::unique_ptr<PtyPort> svs;
  std::uint16_t nmea_port;  ///< navd's, written into navd.toml
};

void write_navd_config(const std::string& dir, const EmulateOptions& opt, const Plan& plan, const Sensors& s) {
  NavdConfigInputs cfg;
  cfg.run_dir = dir;
  cfg.time_scale = opt.speed;
  cfg.nmea_port = s.nmea_port;
  cfg.dvl_port = s.dvl.port();
  cfg.pps_port = s.pps.port();
  cfg.usbl_port = s.usbl ? s.usbl->port() : 0;
  cfg.with_sound_velocity = s.svs != nullptr;
  cfg.control_group = primary_group_name();
  cfg.imu_rate_hz = plan.kvh.data_rate_hz;
  cfg.latencies = plan.lat;
  write_file_atomically(dir + "/navd.toml", navd_config_toml(plan.sc, cfg));
}

void announce_ready(const std::string& dir, const EmulateOptions& opt, const Plan& plan, const Sensors& s) {
  std::fprintf(stderr,
               "navsim emulate: imu %s, gnss %s, depth %s, DVL tcp 127.0.0.1:%u, PPS udp 127.0.0.1:%u, navd NMEA "
               "tcp 127.0.0.1:%u; %.0f s simulated at %gx\n",
               s.imu.slave_path().c_str(), s.gnss.slave_path().c_str(), s.depth.slave_path().c_str(), s.dvl.port(),
               s.pps.port(), s.nmea_port, plan.end_s, opt.speed);
  if (s.usbl) std::fprintf(stderr, "navsim emulate: USBL fixes ($PTSAG) udp 127.0.0.1:%u\n", s.usbl->port());
  if (s.svs) std::fprintf(stderr, "navsim emulate: sound velocity (miniSVS) %s\n", s.svs->slave_path().c_str());
  std::printf("navsim emulate: ready, run dir %s\n", dir.c_str());
  std::fflush(stdout);
}

/// Plays the schedule on the sensors in real time (times --speed), serving the control FIFO.
class Player {
 public:
  Player(const EmulateOptions& opt, const Plan& plan, Sensors& s, const std::string& dir)
      : opt_(opt),
        plan_(plan),
        s_(s),
        control_(dir + "/control"),
        truth_csv_(init_truth_files(plan.sc, dir)),
        clock_{0, opt.speed},
        faults_(clock_, {&s.imu, &s.gnss, &s.depth}, s.dvl),
        dvl_period_ms_(plan.sc.dvl.rate_hz > 0.0 ? 1000.0 / plan.sc.dvl.rate_hz : 0.0),
        dvl_clock_offset_ns_(std::llround(plan.sc.dvl.clock_offset_s * 1e9)),
        dvl_processing_ns_(std::llround((plan.sc.dvl.latency_s - plan.sc.dvl.transmission_delay_s) * 1e9)) {}

  /// Simulated time 0 is now (after "ready" is printed).
  void start_clock() {
    clock_.start_ns = mono_now_ns();
    next_service_ = clock_.start_ns;
    next_flush_ = clock_.start_ns + kFlushEveryNs;
    next_progress_ = clock_.start_ns + kProgressEveryNs;
  }
  /// Until the end of the schedule or a stop signal; returns the events played.
  std::size_t play();
  void progress(double t_s);

 private:
  static TruthCsvWriter init_truth_files(const Scenario& sc, const std::string& dir) {
    write_truth_json(sc, dir + "/truth.json");
    return TruthCsvWriter(dir + "/truth.csv");
  }
  void service(std::int64_t now, std::size_t k);
  void emit(const Transmission& e);
  void emit_gnss(std::size_t i);
  void emit_dvl(std::size_t i);
  void emit_usbl(std::size_t i);

  const EmulateOptions& opt_;
  const Plan& plan_;
  Sensors& s_;
  ControlFifo control_;
  TruthCsvWriter truth_csv_;
  SimClock clock_;
  FaultInjector faults_;
  std::int64_t next_service_ = 0, next_flush_ = 0, next_progress_ = 0;
  std::int64_t prev_ping_ns_ = -1;
  std::uint32_t usbl_frame_ = 0;
  const double dvl_period_ms_;
  const std::int64_t dvl_clock_offset_ns_;
  const std::int64_t dvl_processing_ns_;
};

std::size_t Player::play() {
  const std::vector<Transmission>& events = plan_.play.events;
  std::size_t k = 0;
  while (k < events.size() && !g_stop.load()) {
    const std::int64_t now = mono_now_ns();
    if (now >= next_service_) service(now, k);
    const std::int64_t due = clock_.due_ns(events[k].t_tx_ns);
    if (now < due) {
      sleep_until_ns(std::min(due, next_service_));
      continue;
    }
    emit(events[k++]);
  }
  truth_csv_.flush();
  return k;
}

/// Every kServiceEveryNs: DVL clients and ptys, faults, and the truth and progress on their periods.
void Player::service(std::int64_t now, std::size_t k) {
  s_.dvl.service();
  for (PtyPort* p : {&s_.imu, &s_.gnss, &s_.depth}) p->service();
  const std::int64_t t_sim = clock_.sim_ns_at(now);
  faults_.end_faults(t_sim);
  for (const std::string& line : control_.poll_lines()) faults_.run_command(line, t_sim);
  next_service_ = now + kServiceEveryNs;
  if (now >= next_flush_) {
    truth_csv_.flush();
    next_flush_ = now + kFlushEveryNs;
  }
  if (now >= next_progress_) {
    progress(static_cast<double>(plan_.play.events[k].t_tx_ns) * 1e-9);
    next_progress_ = now + kProgressEveryNs;
  }
}

void Player::emit(const Transmission& e) {
  const std::size_t i = e.index;
  const SensorStreams& st = plan_.st;
  const Playlist& play = plan_.play;
  switch (e.channel) {
    case Channel::imu:
      faults_.to_serial(Stream::imu, s_.imu, kvh_frame(st.imu[i], static_cast<std::uint8_t>(i & 0x7F), plan_.kvh));
      break;
    case Channel::gnss: emit_gnss(i); break;
    case Channel::dvl: emit_dvl(i); break;
    case Channel::depth: faults_.to_serial(Stream::depth, s_.depth, depth_sentence(st.depth[i])); break;
    case Channel::pps: s_.pps.pulse((kUtcStartNs + play.pps_ns[i]) / kNsPerS); break;
    case Channel::truth:
      truth_csv_.row(plan_.truth.at(static_cast<double>(play.truth_ns[i]) * 1e-9), kUtcStartNs + play.truth_ns[i]);
      break;
    case Channel::usbl: emit_usbl(i); break;
    case Channel::sound_velocity:
      if (s_.svs) s_.svs->write(minisvs_line(st.sound_speed[i]));
      break;
  }
}

void Player::emit_gnss(std::size_t i) {
  const GnssEpoch& g = plan_.play.gnss_epochs[i];
  const nav::GnssPosition* fix = g.fix >= 0 ? &plan_.st.gnss[static_cast<std::size_t>(g.fix)] : nullptr;
  faults_.to_serial(Stream::gnss, s_.gnss, gnss_epoch(kUtcStartNs + g.t_ns, fix, g.velocity_n_mps));
}

void Player::emit_dvl(std::size_t i) {
  const std::int64_t ping = plan_.play.dvl_ping_ns[i];
  const double since_ms = prev_ping_ns_ < 0 ? dvl_period_ms_ : static_cast<double>(ping - prev_ping_ns_) * 1e-6;
  prev_ping_ns_ = ping;
  nav::DvlVelocity d = plan_.st.dvl[i];
  if (faults_.lock_lost_at(ping)) {
    d.valid = false;  // sim/aiding_models.cpp's encoding of a lost bottom lock
    d.v_d_mps.setZero();
    d.altitude_m = -1.0;
  }
  // On the DVL's own clock: time of validity at the ping, time of transmission its nominal
  // processing time later; the transfer after it and the latency's jitter are not in them.
  const std::int64_t tov_ns = kUtcStartNs + ping + dvl_clock_offset_ns_;
  faults_.to_dvl(dvl_report(d, plan_.sc.dvl, tov_ns, tov_ns + dvl_processing_ns_, since_ms));
}

void Player::emit_usbl(std::size_t i) {
  const UsblFix& f = plan_.st.usbl[i];
  if (s_.usbl)
    s_.usbl->send(ptsag_sentence(f.fix, kUtcStartNs + f.fix.t_valid.ns, ++usbl_frame_, 1, plan_.sc.depth.surface_height_m));
}

void Player::progress(double t_s) {
  std::fprintf(stderr,
               "navsim emulate: t = %.0f / %.0f s (%s), DVL clients %zu, PPS %llu; bytes dropped imu %llu gnss %llu "
               "depth %llu (queue full); unread, nobody had the port open: imu %llu gnss %llu depth %llu\n",
               t_s, plan_.end_s, phase_at(t_s, opt_.moored_s, plan_.trajectory_end_s), s_.dvl.clients(),
               static_cast<unsigned long long>(s_.pps.pulses_sent()),
               static_cast<unsigned long long>(s_.imu.bytes_dropped()),
               static_cast<unsigned long long>(s_.gnss.bytes_dropped()),
               static_cast<unsigned long long>(s_.depth.bytes_dropped()),
               static_cast<unsigned long long>(s_.imu.bytes_discarded_unread()),
               static_cast<unsigned long long>(s_.gnss.bytes_discarded_unread()),
               static_cast<unsigned long long>(s_.depth.bytes_discarded_unread()));
}

}  // namespace

int run_emulator(const EmulateOptions& opt) {
  validate(opt);
  g_stop.store(false);
  install_signal_handlers();
  Scenario sc = emulated_scenario(opt);
  const std::string dir = make_run_dir(opt.run_dir);
  const Plan plan(std::move(sc), opt);
  Sensors sensors(dir, opt, plan.st);
  Player player(opt, plan, sensors, dir);
  write_navd_config(dir, opt, plan, sensors);
  announce_ready(dir, opt, plan, sensors);

  player.start_clock();
  const std::size_t played = player.play();
  const bool stopped = g_stop.load();
  const auto& events = plan.play.events;
  player.progress(played < events.size() ? static_cast<double>(events[played].t_tx_ns) * 1e-9 : plan.end_s);
  std::fprintf(stderr, "navsim emulate: %s; DVL connections %llu; truth in %s\n",
               stopped ? "stopped by signal" : "end of the scenario",
               static_cast<unsigned long long>(sensors.dvl.connections_accepted()), dir.c_str());
  return 0;
}

}  // namespace sim::emulate
