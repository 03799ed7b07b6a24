// SPDX-License-Identifier: Apache-2.0
// Helpers of the e2e calibration and crash tests, on top of System (e2e_system.hpp): the
// sea-trial mounting the emulator plays, navctl commands with their JSON result, the stored
// calibration as navd's own loader reads it, the truth (DIR/truth.json) and a raw control
// connection for sending a command at a known instant.
#pragma once
#include <sys/inotify.h>
#include <sys/socket.h>
#include <sys/un.h>

#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "daemon/record/calibration_store.hpp"
#include "e2e_system.hpp"

namespace navd_e2e {

/// TRAJ03 with the DVL mounting the paper measured at sea (table 8, as scripts/run.sh plays it):
/// misalignment (0.69, -2.19, 1.36) deg and a 5.4 % scale factor; seed 7 like run.sh.
inline std::vector<std::string> sea_trial_emulator_args() {
  return {"--seed", "7", "--misalignment-deg", "0.69,-2.19,1.36", "--scale-factor", "0.054"};
}

/// A calibration in the units of the protocol and truth.json: degrees and a fraction.
struct CalValues {
  std::array<double, 3> misalignment_deg{};
  double scale_factor = 0.0;
};

inline std::string to_string(const CalValues& v) {
  std::ostringstream s;
  s.precision(10);
  s << "[" << v.misalignment_deg[0] << ", " << v.misalignment_deg[1] << ", " << v.misalignment_deg[2]
    << "] deg, k " << v.scale_factor;
  return s.str();
}

/// {"misalignment_deg": [a, b, g], "scale_factor": k} (status, accept reply, truth.json).
inline std::optional<CalValues> cal_values(const json& j) {
  try {
    CalValues v;
    for (std::size_t i = 0; i < 3; ++i) v.misalignment_deg[i] = j.at("misalignment_deg").at(i).get<double>();
    v.scale_factor = j.at("scale_factor").get<double>();
    return v;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

inline CalValues cal_values(const nav::DvlCalibration& c) {
  CalValues v;
  for (int i = 0; i < 3; ++i) v.misalignment_deg[static_cast<std::size_t>(i)] = c.misalignment_rad[i] / kDegToRad;
  v.scale_factor = c.scale_factor;
  return v;
}

inline CalValues cal_sigmas(const nav::DvlCalibration& c) {
  CalValues v;
  for (int i = 0; i < 3; ++i) v.misalignment_deg[static_cast<std::size_t>(i)] = c.sigma_misalignment_rad[i] / kDegToRad;
  v.scale_factor = c.sigma_scale_factor;
  return v;
}

/// Equal up to the degree <-> radian round trip of the file (the values themselves are written
/// with all their digits, daemon/record/calibration_toml.cpp).
inline bool same_values(const CalValues& a, const CalValues& b) {
  constexpr double kDegTol = 1e-9, kScaleTol = 1e-12;
  for (std::size_t i = 0; i < 3; ++i)
    if (!(std::abs(a.misalignment_deg[i] - b.misalignment_deg[i]) <= kDegTol)) return false;
  return std::abs(a.scale_factor - b.scale_factor) <= kScaleTol;
}

inline std::optional<CalValues> read_truth_json(const System& sys) {
  try {
    return cal_values(json::parse(navd_test::read_file(sys.dir() + "/truth.json")));
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

/// Horizontal speed of the truth (DIR/truth.csv, columns of sim/wire_export.hpp) at the row
/// nearest to t_s, once the emulator has written past t_s (it flushes as it goes; waits up to
/// 20 s); nullopt when it never does.
inline std::optional<double> truth_speed_mps(const System& sys, double t_s) {
  std::optional<double> best;
  const bool written = poll_until(
      [&] {
        std::istringstream in(navd_test::read_file(sys.dir() + "/truth.csv"));
        std::string line;
        std::getline(in, line);
        best.reset();
        double best_dt = 1e9;
        bool passed = false;
        while (std::getline(in, line)) {
          double t, lat, lon, h, vn, ve;
          if (std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf", &t, &lat, &lon, &h, &vn, &ve) != 6) continue;
          if (std::abs(t - t_s) < best_dt) {
            best_dt = std::abs(t - t_s);
            best = std::hypot(vn, ve);
          }
          if (t > t_s) passed = true;
        }
        return passed && best.has_value();
      },
      20s);
  return written ? best : std::nullopt;
}

/// <state_directory>/calibration.toml: the emulator's navd.toml puts the state directory in DIR/state.
inline std::string stored_calibration_path(const System& sys) {
  return navd::record::CalibrationStore::path_in(sys.dir() + "/state");
}

struct NavctlOutcome {
  int exit_code = -1;
  std::string out;
  std::optional<json> result;  ///< the JSON after "<cmd>: done " (navctl's command output)
};

/// Runs `navctl --socket DIR/navd.sock <args>` (stderr kept with the output for messages).
inline NavctlOutcome navctl(const System& sys, const std::string& args) {
  NavctlOutcome o;
  o.exit_code = navd_test::run_command(std::string(NAVCTL_EXE) + " --timeout 10 --socket " + sys.socket_path() +
                                           " " + args + " 2>&1",
                                       &o.out);
  const auto done = o.out.find(": done ");
  if (done != std::string::npos) {
    try {
      o.result = json::parse(o.out.substr(done + 7));
    } catch (const std::exception&) {
    }
  }
  return o;
}

/// A control socket connection of our own: a command is written at a known instant, and what
/// navd answered before it died can still be read from our end afterwards.
class ControlConnection {
 public:
  explicit ControlConnection(const std::string& socket_path) {
    fd_ = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_un a{};
    a.sun_family = AF_UNIX;
    if (fd_ < 0 || socket_path.size() >= sizeof a.sun_path) return;
    std::copy(socket_path.begin(), socket_path.end(), a.sun_path);
    if (::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
      ::close(fd_);
      fd_ = -1;
    }
  }
  ~ControlConnection() {
    if (fd_ >= 0) ::close(fd_);
  }
  ControlConnection(const ControlConnection&) = delete;
  ControlConnection& operator=(const ControlConnection&) = delete;

  bool connected() const { return fd_ >= 0; }
  bool send_line(const std::string& line) {
    const std::string text = line + "\n";
    return fd_ >= 0 && ::send(fd_, text.data(), text.size(), MSG_NOSIGNAL) == static_cast<ssize_t>(text.size());
  }
  /// Everything readable until the peer closes or `wait` passes without data.
  std::string read_all(std::chrono::milliseconds wait) {
    std::string text;
    while (fd_ >= 0) {
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, static_cast<int>(wait.count())) <= 0) break;
      char buf[4096];
      const ssize_t n = ::read(fd_, buf, sizeof buf);
      if (n <= 0) break;
      text.append(buf, static_cast<std::size_t>(n));
    }
    return text;
  }
  /// Everything until the peer closes (a dead navd: the kernel closed its end), or `deadline`
  /// passes, which only a hang reaches.
  std::string read_until_closed(std::chrono::milliseconds deadline) {
    std::string text;
    const auto end = std::chrono::steady_clock::now() + deadline;
    while (fd_ >= 0 && std::chrono::steady_clock::now() < end) {
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, 100) <= 0) continue;
      char buf[4096];
      const ssize_t n = ::read(fd_, buf, sizeof buf);
      if (n <= 0) break;
      text.append(buf, static_cast<std::size_t>(n));
    }
    return text;
  }

 private:
  int fd_ = -1;
};

/// Watches a directory (inotify) so a test can act the moment a file there is created, closed
/// after writing, or renamed into place: the steps of navd's atomic save.
class DirWatch {
 public:
  explicit DirWatch(const std::string& dir) {
    fd_ = ::inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
    if (fd_ >= 0 && ::inotify_add_watch(fd_, dir.c_str(), IN_CREATE | IN_CLOSE_WRITE | IN_MOVED_TO) < 0) {
      ::close(fd_);
      fd_ = -1;
    }
  }
  ~DirWatch() {
    if (fd_ >= 0) ::close(fd_);
  }
  DirWatch(const DirWatch&) = delete;
  DirWatch& operator=(const DirWatch&) = delete;

  bool ok() const { return fd_ >= 0; }
  /// Blocks until an event with one of `mask`'s bits on a name starting with `prefix`; false on timeout.
  bool wait_for(std::uint32_t mask, const std::string& prefix, std::chrono::milliseconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (fd_ >= 0 && std::chrono::steady_clock::now() < end) {
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, 50) <= 0) continue;
      alignas(inotify_event) char buf[4096];
      const ssize_t n = ::read(fd_, buf, sizeof buf);
      for (ssize_t off = 0; n > 0 && off < n;) {
        const auto* e = reinterpret_cast<const inotify_event*>(buf + off);
        if ((e->mask & mask) != 0 && e->len > 0 && std::string(e->name).rfind(prefix, 0) == 0) return true;
        off += static_cast<ssize_t>(sizeof(inotify_event) + e->len);
      }
    }
    return false;
  }

 private:
  int fd_ = -1;
};

/// The reply with `id` among the lines navd wrote, if it is there.
inline std::optional<json> reply_with_id(const std::string& lines, int id) {
  std::istringstream in(lines);
  std::string line;
  while (std::getline(in, line)) {
    try {
      const json j = json::parse(line);
      if (j.value("type", "") == "reply" && j.contains("id") && j["id"].is_number_integer() && j["id"].get<int>() == id)
        return j;
    } catch (const std::exception&) {
    }
  }
  return std::nullopt;
}

/// Milliseconds of wall time for `sim_s` simulated seconds at `speed`.
inline std::chrono::milliseconds wall_for(double sim_s, double speed) {
  return std::chrono::milliseconds(static_cast<long long>(sim_s / speed * 1000.0));
}

}  // namespace navd_e2e
