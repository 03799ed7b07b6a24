// SPDX-License-Identifier: Apache-2.0
// The faults DIR/control asks for (control_command.hpp), applied to the emulator's sensors:
// garbage and closes at once, a cut on the stream's next message, a lost DVL bottom lock for
// the pings inside its window, and the end of each fault when its simulated time is up.
#pragma once
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "sim/emulate/control_command.hpp"
#include "sim/emulate/dvl_tcp_server.hpp"
#include "sim/emulate/pty_port.hpp"
#include "sim/emulate/sim_clock.hpp"

namespace sim::emulate {

class FaultInjector {
 public:
  /// The serial streams' ports in Stream order (imu, gnss, depth).
  FaultInjector(const SimClock& clock, std::array<PtyPort*, 3> ptys, DvlTcpServer& dvl)
      : clock_(clock), ptys_(ptys), dvl_(dvl) {}

  /// One control line at simulated time t_sim_ns; a bad line is logged and ignored.
  void run_command(const std::string& line, std::int64_t t_sim_ns);
  /// Ends the faults whose time is up; a port that cannot be reopened is tried again next time.
  void end_faults(std::int64_t t_sim_ns);

  /// A message to a serial stream, or its first half only when a cut is due on it.
  void to_serial(Stream s, PtyPort& port, std::span<const std::uint8_t> msg);
  void to_serial(Stream s, PtyPort& port, std::string_view text) {
    to_serial(s, port, {reinterpret_cast<const std::uint8_t*>(text.data()), text.size()});
  }
  /// A line to every DVL client, or its first half only when a cut is due on the DVL.
  void to_dvl(std::string_view line);

  /// Whether the DVL has lost bottom lock for a ping at simulated time ping_ns.
  bool lock_lost_at(std::int64_t ping_ns) const { return ping_ns >= lock_lost_from_ns_ && ping_ns < lock_lost_until_ns_; }

 private:
  void inject_garbage(const ControlCommand& c, PtyPort* pty);
  void close_stream(const ControlCommand& c, PtyPort* pty, std::int64_t t_sim_ns, std::int64_t until);

  const SimClock& clock_;
  std::array<PtyPort*, 3> ptys_;
  DvlTcpServer& dvl_;
  // The "until" times are simulated ns, -1 = none.
  std::array<std::int64_t, 3> pty_closed_until_{-1, -1, -1};
  std::int64_t dvl_stopped_until_ = -1;
  std::int64_t lock_lost_from_ns_ = -1, lock_lost_until_ns_ = -1;
  // The streams whose next message is cut: the seconds they then stay closed, -1 = none.
  std::array<double, 4> cut_next_for_s_{-1.0, -1.0, -1.0, -1.0};
  unsigned dvl_restart_failures_ = 0;
  unsigned noise_seed_ = 1;
};

}  // namespace sim::emulate
