// SPDX-License-Identifier: Apache-2.0
// The service manager's notification protocol (sd_notify(3)): navd runs as Type=notify,
// says READY=1 once the configuration is loaded and the sensors are opened, keeps a one-line
// STATUS= with its phase, and pings WATCHDOG=1 while the navigation thread is alive.
// Every call is a no-op (returns false) when NOTIFY_SOCKET is unset, i.e. outside systemd.
// Thread-safe: sd_notify opens, sends and closes its own socket per call.
#pragma once
#include <chrono>
#include <optional>
#include <string>
#include <string_view>

namespace navd::notify {

/// READY=1: start-up finished (systemd considers the unit started).
bool ready() noexcept;
/// STATUS=<text>: one line shown by `systemctl status`; newlines become spaces.
bool status(std::string_view text) noexcept;
/// WATCHDOG=1: keep-alive; send only while the navigation thread makes progress.
bool watchdog() noexcept;
/// STOPPING=1: a clean stop has begun.
bool stopping() noexcept;
/// RELOADING=1 with MONOTONIC_USEC (sd_notify(3), needed by Type=notify-reload);
/// send ready() again when the reload is done.
bool reloading() noexcept;

/// The watchdog timeout systemd expects pings within (WatchdogSec=, via WATCHDOG_USEC and
/// WATCHDOG_PID), or nullopt when the watchdog is off or the variables are malformed.
std::optional<std::chrono::microseconds> watchdog_interval() noexcept;
/// Half of watchdog_interval(): sd_watchdog_enabled(3) recommends pinging at half the timeout.
std::optional<std::chrono::microseconds> watchdog_ping_period() noexcept;

/// The STATUS= payload for text: control characters (newlines included) become spaces,
/// since the datagram is newline-separated KEY=VALUE assignments.
std::string status_assignment(std::string_view text);

}  // namespace navd::notify
