// SPDX-License-Identifier: Apache-2.0
#include "sim/wire_export.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "sim/wire_messages.hpp"

namespace sim {

namespace {

constexpr std::int64_t kNsPerS = 1'000'000'000LL;
constexpr std::int64_t kNsPerDay = 86'400LL * kNsPerS;

class Out {
 public:
  Out(const std::string& dir, const char* name)
      : f_(std::fopen((dir + "/" + name).c_str(), "wb"), &std::fclose), path_(dir + "/" + name) {
    if (!f_) throw std::runtime_error("cannot write " + path_);
  }
  void write(const void* p, std::size_t n) {
    if (n > 0 && std::fwrite(p, 1, n, f_.get()) != n) throw std::runtime_error("write error on " + path_);
  }
  void write(std::string_view s) { write(s.data(), s.size()); }
  void close() {
    if (std::fclose(f_.release()) != 0) throw std::runtime_error("write error on " + path_);
  }

 private:
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f_;
  std::string path_;
};

/// Digits only -> value; false if empty, not digits or more than 18 digits.
bool parse_digits(std::string_view s, std::int64_t& out) {
  if (s.empty() || s.size() > 18) return false;
  out = 0;
  for (char c : s) {
    if (c < '0' || c > '9') return false;
    out = out * 10 + (c - '0');
  }
  return true;
}

/// ".ddd" (up to 9 digits, possibly empty string = no fraction) -> ns.
bool parse_fraction_ns(std::string_view s, std::int64_t& ns) {
  ns = 0;
  if (s.empty()) return true;
  if (s[0] != '.' || s.size() < 2 || s.size() > 10) return false;
  std::int64_t v = 0;
  if (!parse_digits(s.substr(1), v)) return false;
  for (std::size_t i = s.size() - 1; i < 9; ++i) v *= 10;
  ns = v;
  return true;
}


std::size_t write_kvh(const SensorStreams& st, const std::string& dir, const WireOptions& opt) {
  const drivers::KvhConfig cfg = wire_kvh_config(st);
  Out f(dir, "imu.kvh");
  std::size_t k = 0;
  for (const nav::ImuSample& s : st.imu) {
    const auto frame = kvh_frame(s, static_cast<std::uint8_t>(k & 0x7F), cfg, opt.kvh_temperature);
    f.write(frame.data(), frame.size());
    ++k;
  }
  f.close();
  return k;
}

void write_gnss(const Scenario& sc, const SensorStreams& st, const std::string& dir, const WireOptions& opt,
                WireCounts& c) {
  Out f(dir, "gnss.nmea");
  auto epoch = [&](std::int64_t t_ns, const nav::GnssPosition* p, const nav::GnssVelocity* v) {
    std::optional<nav::Vec3> velocity_n_mps;
    if (p && v) velocity_n_mps = v->v_n_mps;
    std::string text;
    try {
      text = gnss_epoch(opt.utc_start_unix_ns + t_ns, p, velocity_n_mps, WithVtg::no);
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(std::string("navsim export --wire: ") + e.what() + " at t = " +
                               std::to_string(static_cast<double>(t_ns) * 1e-9) + " s");
    }
    f.write(text);
    c.nmea_sentences += static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
    if (p) ++c.gnss_fixes;
    else ++c.gnss_no_fix;
  };

  auto velocity_of = [&](std::size_t i) -> const nav::GnssVelocity* {
    if (!sc.gnss.velocity || i >= st.gnss_velocity.size()) return nullptr;
    return st.gnss_velocity[i].t_valid.ns == st.gnss[i].t_valid.ns ? &st.gnss_velocity[i] : nullptr;
  };
  // Every fix of the stream, plus a no-fix epoch for each receiver epoch lost to an outage.
  std::size_t i = 0;
  const std::int64_t end_ns = st.imu.empty() ? 0 : st.imu.back().t.ns;
  if (sc.gnss.enabled) {
    for (const std::int64_t t : sensor_ticks(sc.gnss.rate_hz, st.imu_period_ns, end_ns)) {
      for (; i < st.gnss.size() && st.gnss[i].t_valid.ns < t; ++i) epoch(st.gnss[i].t_valid.ns, &st.gnss[i], velocity_of(i));
      if (i < st.gnss.size() && st.gnss[i].t_valid.ns == t) {
        epoch(t, &st.gnss[i], velocity_of(i));
        ++i;
      } else if (inside(sc.gnss.outages, static_cast<double>(t) * 1e-9)) {
        epoch(t, nullptr, nullptr);
      }
    }
  }
  for (; i < st.gnss.size(); ++i) epoch(st.gnss[i].t_valid.ns, &st.gnss[i], velocity_of(i));
  f.close();
}

std::size_t write_dvl(const Scenario& sc, const SensorStreams& st, const std::string& dir, const WireOptions& opt) {
  Out f(dir, "dvl.jsonl");
  const double period_ms = sc.dvl.rate_hz > 0.0 ? 1000.0 / sc.dvl.rate_hz : 0.0;
  std::int64_t prev_ns = -1;
  for (const nav::DvlVelocity& d : st.dvl) {
    const double since_ms = prev_ns < 0 ? period_ms : static_cast<double>(d.t_valid.ns - prev_ns) * 1e-6;
    prev_ns = d.t_valid.ns;
    // The export carries no DVL latency: validity and transmission are the report's time.
    const std::int64_t utc_ns = opt.utc_start_unix_ns + d.t_valid.ns;
    f.write(dvl_report(d, sc.dvl, utc_ns, utc_ns, since_ms));
  }
  f.close();
  return st.dvl.size();
}

std::size_t write_depth(const SensorStreams& st, const std::string& dir) {
  Out f(dir, "depth.prvat");
  for (const nav::Depth& d : st.depth) f.write(depth_sentence(d));
  f.close();
  return st.depth.size();
}

}  // namespace

WireUtc wire_utc(std::int64_t unix_ns) {
  std::int64_t days = unix_ns / kNsPerDay;
  std::int64_t rem = unix_ns % kNsPerDay;
  if (rem < 0) {
    rem += kNsPerDay;
    --days;
  }
  const std::chrono::year_month_day ymd{std::chrono::sys_days{std::chrono::days{days}}};
  WireUtc u;
  u.tod.ns = rem;
  u.date = {static_cast<int>(ymd.year()), static_cast<int>(static_cast<unsigned>(ymd.month())),
            static_cast<int>(static_cast<unsigned>(ymd.day()))};
  u.unix_us = (unix_ns >= 0 ? unix_ns : unix_ns - 999) / 1000;
  return u;
}

std::int64_t parse_wire_utc_start(const std::string& text) {
  const std::string_view s(text);
  const auto bad = [&] {
    return std::invalid_argument("--wire-utc-start: '" + text +
                                 "' is neither YYYY-MM-DDTHH:MM:SS[.fff]Z nor Unix seconds");
  };
  std::int64_t frac = 0;
  if (s.size() >= 20 && s[4] == '-' && s[7] == '-' && s[10] == 'T' && s[13] == ':' && s[16] == ':' && s.back() == 'Z') {
    std::int64_t y = 0, mo = 0, d = 0, h = 0, mi = 0, sec = 0;
    if (!parse_digits(s.substr(0, 4), y) || !parse_digits(s.substr(5, 2), mo) || !parse_digits(s.substr(8, 2), d) ||
        !parse_digits(s.substr(11, 2), h) || !parse_digits(s.substr(14, 2), mi) || !parse_digits(s.substr(17, 2), sec) ||
        !parse_fraction_ns(s.substr(19, s.size() - 20), frac))
      throw bad();
    const std::chrono::year_month_day ymd{std::chrono::year{static_cast<int>(y)},
                                          std::chrono::month{static_cast<unsigned>(mo)},
                                          std::chrono::day{static_cast<unsigned>(d)}};
    if (!ymd.ok() || h > 23 || mi > 59 || sec > 59) throw bad();
    const std::int64_t days = std::chrono::sys_days{ymd}.time_since_epoch().count();
    return ((days * 24 + h) * 60 + mi) * 60 * kNsPerS + sec * kNsPerS + frac;
  }
  const std::size_t dot = s.find('.');
  std::int64_t whole = 0;
  if (!parse_digits(s.substr(0, dot), whole) || whole > 4'000'000'000LL ||
      !parse_fraction_ns(dot == std::string_view::npos ? std::string_view{} : s.substr(dot), frac))
    throw bad();
  return whole * kNsPerS + frac;
}

drivers::KvhConfig wire_kvh_config(const SensorStreams& st) {
  drivers::KvhConfig cfg;
  cfg.format = drivers::KvhFormat::A;
  cfg.gyro_mode = drivers::KvhGyroMode::delta;
  cfg.angle_unit = drivers::KvhAngleUnit::rad;
  cfg.accel_mode = drivers::KvhAccelMode::delta_velocity_mps;
  cfg.data_rate_hz = 1e9 / static_cast<double>(st.imu_period_ns);
  return cfg;
}

drivers::depth::DepthConfig wire_depth_config() { return {}; }

WireCounts export_wire(const Scenario& sc, const SensorStreams& st, const std::string& dir, const WireOptions& opt) {
  std::filesystem::create_directories(dir);
  WireCounts c;
  c.kvh_frames = write_kvh(st, dir, opt);
  write_gnss(sc, st, dir, opt, c);
  c.dvl_reports = write_dvl(sc, st, dir, opt);
  c.depth_sentences = write_depth(st, dir);
  return c;
}

}  // namespace sim
