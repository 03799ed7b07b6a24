// SPDX-License-Identifier: Apache-2.0
// Load on navd's servers: 50 clients on the NMEA TCP server and 20 on the
// control socket for 60 s of wall time at speed 1 (real time), some of them never reading,
// written here as plain sockets in one poll loop (70 processes would load the machine more than
// navd does). The load starts once navd navigates, so the NMEA clients get the full sentence set
// at its rates: while navd aligns its navigation thread already runs the whole filter (the fine
// alignment is the Kalman filter with every aiding) but the outputs send only ZDA. To navigate
// within the label's budget at speed 1 the alignment is the in-motion one and ends at a 1 deg
// heading sigma (kQuickAlignmentHeadingSigmaDeg, ~60 s); the test measures the servers, not the
// alignment, and its position check is against the sigma navd reports.
// NAVD_E2E_LOAD_SPEED=N (up to 20) runs the same load with N times the traffic per wall second.
//   NMEA: 40 clients read, 10 never read. navd drops a client once its backlog passes 64 KiB;
//   at speed 1 a silent client is offered ~140 KiB in 60 s (~34 sentences/s), about what the
//   kernel's loopback socket buffers hold plus that backlog, so it may or may not be dropped
//   within the window (none was in the runs measured; more traffic per second, NAVD_E2E_LOAD_SPEED,
//   fills it sooner).
//   Control: 5 subscribe to telemetry and read it, 5 subscribe and never read (dropped at the
//   1 MiB subscriber backlog, not counted in the status), 5 ask for the status every 2 s and
//   read the replies, 5 connect and do nothing.
// Asserted: the navigation is unaffected (no IMU queue overflow, no IMU gap, mode navigating,
// position within kSigmaBound sigma of the truth and the absolute GNSS bound), every reading
// client receives throughout (sentences / telemetry / replies in each 10 s window) and is never
// closed, navd drops NMEA clients only among the silent ones (dropped <= 10, >= 40 connected at
// the end), navd's RSS bounded. The nav step's longest time is printed, not asserted
// (wall-clock timing on a shared machine).
#include <gtest/gtest.h>

#include <sys/un.h>

#include <cstdio>
#include <cstdlib>

#include "e2e_system.hpp"

namespace {

using namespace navd_e2e;
using Clock = std::chrono::steady_clock;

double load_speed() {
  const char* s = std::getenv("NAVD_E2E_LOAD_SPEED");
  const double v = s ? std::atof(s) : 0.0;
  return v > 0.0 && v <= 20.0 ? v : 1.0;
}
constexpr int kLoadS = 60;
constexpr int kWindowS = 10;
constexpr int kWindows = kLoadS / kWindowS;
constexpr int kNmeaReaders = 40, kNmeaSilent = 10;
constexpr int kSubscribers = 5, kSilentSubscribers = 5, kRequesters = 5, kIdle = 5;

int connect_tcp(int port) {
  const int s = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (connect(s, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    close(s);
    return -1;
  }
  return s;
}

int connect_unix(const std::string& path) {
  const int s = socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  std::snprintf(a.sun_path, sizeof a.sun_path, "%s", path.c_str());
  if (connect(s, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    close(s);
    return -1;
  }
  return s;
}

bool send_line(int fd, const std::string& line) {
  const std::string l = line + "\n";
  return send(fd, l.data(), l.size(), MSG_NOSIGNAL) == static_cast<ssize_t>(l.size());
}

struct Client {
  enum class Role { nmea, subscriber, requester } role = Role::nmea;
  int fd = -1;
  std::string partial;
  std::array<int, kWindows> lines{};  ///< complete lines of the expected kind per window
  bool closed = false;                ///< navd closed it (or an error)
  int next_id = 1;
};

/// Reads what arrived; counts lines of the kind this client waits for in window w.
void drain(Client& c, int w) {
  char buf[16384];
  for (;;) {
    const ssize_t n = recv(c.fd, buf, sizeof buf, MSG_DONTWAIT);
    if (n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) {
      c.closed = true;
      return;
    }
    if (n < 0) return;
    c.partial.append(buf, static_cast<std::size_t>(n));
    for (std::size_t nl; (nl = c.partial.find('\n')) != std::string::npos; c.partial.erase(0, nl + 1)) {
      const std::string line = c.partial.substr(0, nl);
      bool counts = false;
      if (c.role == Client::Role::nmea) {
        counts = !line.empty() && line[0] == '$';
      } else {
        const std::string want = c.role == Client::Role::subscriber ? "\"type\":\"telemetry\"" : "\"type\":\"reply\"";
        counts = line.find(want) != std::string::npos && line.find("\"ok\":false") == std::string::npos;
      }
      if (counts && w >= 0 && w < kWindows) ++c.lines[static_cast<std::size_t>(w)];
    }
  }
}

Client make_client(Client::Role role, int fd) {
  Client c;
  c.role = role;
  c.fd = fd;
  return c;
}

std::uint64_t u64(const json& j, const std::string& key) { return j.value(key, std::uint64_t{0}); }

TEST(E2eLoad, SeventyClientsLeaveNavigationAndReadersUnaffected) {
  // Quick in-motion alignment (--moored-s 0): ~60 simulated s; 240 are ample.
  const double speed = load_speed();
  const auto launched = Clock::now();
  System sys({speed, 0.0, {}, kQuickAlignmentHeadingSigmaDeg});
  ASSERT_TRUE(sys.start()) << sys.logs();
  const auto nav = sys.wait_mode({"navigating"}, std::chrono::milliseconds(static_cast<int>(240.0 / speed * 1000)));
  ASSERT_TRUE(nav && nav->value("mode", "") == "navigating") << (nav ? nav->dump() : "no status") << sys.logs();
  const auto aligned_wall = Clock::now();
  const int port = sys.nmea_port();
  ASSERT_GT(port, 0);
  const long rss0 = rss_kib(sys.navd().pid());
  const auto before = sys.status();
  ASSERT_TRUE(before) << sys.logs();

  std::vector<Client> clients;
  std::vector<int> silent;  // connected, never read (and the idle control clients)
  for (int i = 0; i < kNmeaReaders; ++i) clients.push_back(make_client(Client::Role::nmea, connect_tcp(port)));
  for (int i = 0; i < kNmeaSilent; ++i) silent.push_back(connect_tcp(port));
  for (int i = 0; i < kSubscribers; ++i) clients.push_back(make_client(Client::Role::subscriber, connect_unix(sys.socket_path())));
  for (int i = 0; i < kRequesters; ++i) clients.push_back(make_client(Client::Role::requester, connect_unix(sys.socket_path())));
  for (int i = 0; i < kSilentSubscribers + kIdle; ++i) silent.push_back(connect_unix(sys.socket_path()));
  for (const Client& c : clients) ASSERT_GE(c.fd, 0);
  for (int fd : silent) ASSERT_GE(fd, 0);
  const std::string subscribe = R"({"protocol":"navd.v1","id":1,"cmd":"subscribe","telemetry":true})";
  for (const Client& c : clients) {
    if (c.role == Client::Role::subscriber) {
      ASSERT_TRUE(send_line(c.fd, subscribe));
    }
  }
  for (int i = kNmeaSilent; i < kNmeaSilent + kSilentSubscribers; ++i) {
    ASSERT_TRUE(send_line(silent[static_cast<std::size_t>(i)], subscribe));
  }

  const auto start = Clock::now();
  auto next_request = start;
  std::vector<pollfd> pf;
  for (const Client& c : clients) pf.push_back({c.fd, POLLIN, 0});
  double step_max_us = 0.0;
  auto next_status = start + std::chrono::seconds(kWindowS);
  for (auto now = start; now < start + std::chrono::seconds(kLoadS); now = Clock::now()) {
    const int w = static_cast<int>(std::chrono::duration_cast<std::chrono::seconds>(now - start).count()) / kWindowS;
    if (now >= next_request) {
      for (Client& c : clients)
        if (c.role == Client::Role::requester && !c.closed)
          send_line(c.fd, R"({"protocol":"navd.v1","id":)" + std::to_string(++c.next_id) + R"(,"cmd":"status"})");
      next_request = now + 2s;
    }
    if (now >= next_status) {  // navctl: a 71st client, every window
      if (const auto st = sys.status()) step_max_us = std::max(step_max_us, (*st)["counters"].value("step_time_max_us", 0.0));
      next_status = now + std::chrono::seconds(kWindowS);
    }
    if (poll(pf.data(), pf.size(), 50) <= 0) continue;
    for (std::size_t i = 0; i < clients.size(); ++i)
      if (pf[i].revents != 0 && !clients[i].closed) drain(clients[i], w);
  }

  const auto after = sys.status();
  ASSERT_TRUE(after) << sys.logs();
  const long rss1 = rss_kib(sys.navd().pid());
  step_max_us = std::max(step_max_us, (*after)["counters"].value("step_time_max_us", 0.0));

  // Every reading client received throughout.
  std::array<int, 3> starved{};
  std::array<long, 3> total{};
  for (const Client& c : clients) {
    const auto r = static_cast<std::size_t>(c.role);
    EXPECT_FALSE(c.closed) << "navd closed a reading client (role " << r << ")";
    for (int n : c.lines) {
      total[r] += n;
      if (n == 0) ++starved[r];
    }
  }
  EXPECT_EQ(starved[0], 0) << "NMEA client windows without a sentence";
  EXPECT_EQ(starved[1], 0) << "subscriber windows without telemetry";
  EXPECT_EQ(starved[2], 0) << "requester windows without a reply";

  // The navigation unaffected.
  const json& c0 = (*before)["counters"];
  const json& c1 = (*after)["counters"];
  EXPECT_EQ(u64(c1, "imu_queue_overflows"), u64(c0, "imu_queue_overflows"));
  EXPECT_EQ(u64(c1, "aiding_queue_overflows"), u64(c0, "aiding_queue_overflows"));
  EXPECT_EQ(u64(c1, "imu_gaps"), u64(c0, "imu_gaps"));
  EXPECT_EQ(u64((*after)["time_sync"], "imu_gaps"), u64((*before)["time_sync"], "imu_gaps"));
  EXPECT_EQ(u64((*after)["time_sync"], "imu_lost_samples"), u64((*before)["time_sync"], "imu_lost_samples"));
  const json imu1 = entry(*after, "sensors", "name", "imu"), imu0 = entry(*before, "sensors", "name", "imu");
  EXPECT_EQ(u64(imu1, "queue_overflows"), u64(imu0, "queue_overflows"));
  EXPECT_EQ(after->value("mode", ""), "navigating") << after->dump();
  EXPECT_EQ(position_outside_sigma(sys, *after, 2.0), "");  // 2 m: see e2e_alignment_test.cpp
  EXPECT_EQ(position_outside_absolute(sys, *after), "");

  // Memory bounded: what navd may hold for these clients is its per-client backlog bounds
  // (config: 1 MiB per control subscriber, 64 KiB per NMEA client; the silent ones fill theirs),
  // plus 8 MiB for the allocator's arenas and the status history. Growth beyond that would be a
  // leak or an unbounded queue.
  const long bound_kib = rss0 + kSilentSubscribers * 1024 + kNmeaSilent * 64 + 8 * 1024;
  ASSERT_GT(rss0, 0);
  EXPECT_LE(rss1, bound_kib) << "RSS " << rss0 << " -> " << rss1 << " KiB";

  std::uint64_t nmea_clients = 0, nmea_dropped0 = 0, nmea_dropped1 = 0;
  for (const auto& o : (*after)["outputs"]) {
    nmea_clients += u64(o, "clients");
    nmea_dropped1 += u64(o, "dropped_clients");
  }
  for (const auto& o : (*before)["outputs"]) nmea_dropped0 += u64(o, "dropped_clients");
  // Only silent clients are ever dropped: every reader is still connected at the end.
  EXPECT_LE(nmea_dropped1 - nmea_dropped0, static_cast<std::uint64_t>(kNmeaSilent));
  EXPECT_GE(nmea_clients, static_cast<std::uint64_t>(kNmeaReaders));
  std::printf("[load] %d s at speed %g after alignment at %.0f s wall; NMEA clients connected at the end %llu "
              "(dropped %llu), sentences read %ld by %d readers, telemetry lines %ld by %d subscribers, replies %ld "
              "by %d requesters; RSS %ld -> %ld KiB (bound %ld); step_time_max_us max %.0f; mode %s, error %.2f m, "
              "sigma %.2f m\n",
              kLoadS, speed, std::chrono::duration<double>(aligned_wall - launched).count(),
              static_cast<unsigned long long>(nmea_clients),
              static_cast<unsigned long long>(nmea_dropped1 - nmea_dropped0), total[0], kNmeaReaders, total[1],
              kSubscribers, total[2], kRequesters, rss0, rss1, bound_kib, step_max_us, after->value("mode", "").c_str(),
              horizontal_error_norm_m(sys, *after), horizontal_sigma_m(*after));
  for (const Client& c : clients) close(c.fd);
  for (int fd : silent) close(fd);
}

}  // namespace
