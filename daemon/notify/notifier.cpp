// SPDX-License-Identifier: Apache-2.0
#include "daemon/notify/notifier.hpp"

#include <systemd/sd-daemon.h>

#include <cstdint>
#include <ctime>
#include <string>

namespace navd::notify {
namespace {

// sd_notify returns > 0 when the datagram was sent, 0 without NOTIFY_SOCKET, < 0 on error.
bool send(const char* assignments) noexcept { return sd_notify(0, assignments) > 0; }

}  // namespace

std::string status_assignment(std::string_view text) {
  std::string out = "STATUS=";
  out.reserve(out.size() + text.size());
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    out.push_back(u < 0x20 || u == 0x7f ? ' ' : c);
  }
  return out;
}

bool ready() noexcept { return send("READY=1"); }

bool status(std::string_view text) noexcept {
  try {
    return send(status_assignment(text).c_str());
  } catch (...) {  // allocation failure: a missing status line is not worth a crash
    return false;
  }
}

bool watchdog() noexcept { return send("WATCHDOG=1"); }

bool stopping() noexcept { return send("STOPPING=1"); }

bool reloading() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  const long long usec = static_cast<long long>(ts.tv_sec) * 1'000'000 + ts.tv_nsec / 1000;
  return sd_notifyf(0, "RELOADING=1\nMONOTONIC_USEC=%lld", usec) > 0;
}

std::optional<std::chrono::microseconds> watchdog_interval() noexcept {
  std::uint64_t usec = 0;
  // > 0: enabled for this process; 0: off (or meant for another PID); < 0: malformed variables.
  if (sd_watchdog_enabled(0, &usec) <= 0 || usec == 0) return std::nullopt;
  return std::chrono::microseconds(static_cast<std::chrono::microseconds::rep>(usec));
}

std::optional<std::chrono::microseconds> watchdog_ping_period() noexcept {
  const auto interval = watchdog_interval();
  if (!interval) return std::nullopt;
  return *interval / 2;
}

}  // namespace navd::notify
