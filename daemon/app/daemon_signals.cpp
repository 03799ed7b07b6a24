// SPDX-License-Identifier: Apache-2.0
#include "daemon/app/daemon_signals.hpp"

#include "daemon/log/log.hpp"
#include "daemon/notify/notifier.hpp"

namespace navd {

void DaemonSignals::arm() {
  signals_.async_wait([this](const boost::system::error_code& ec, int s) {
    if (!ec) on_signal(s);
  });
}

void DaemonSignals::on_signal(int sig) {
  if (sig == SIGHUP) {
    notify::reloading();
    on_hangup_();
    notify::ready();
    arm();
    return;
  }
  log::info("signal {}: clean stop", sig == SIGTERM ? "TERM" : "INT");
  on_stop_();
}

}  // namespace navd
