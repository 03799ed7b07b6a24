// SPDX-License-Identifier: Apache-2.0
#include "sim/emulate/fault_injector.hpp"

#include <cstdio>
#include <variant>

#include "sim/emulate/control_fifo.hpp"

namespace sim::emulate {

void FaultInjector::run_command(const std::string& line, std::int64_t t_sim_ns) {
  const auto parsed = parse_control_command(line);
  if (const auto* why = std::get_if<std::string>(&parsed)) {
    std::fprintf(stderr, "navsim emulate: control: ignored: %s\n", why->c_str());
    return;
  }
  const ControlCommand& c = std::get<ControlCommand>(parsed);
  const char* name = to_string(c.stream);
  const std::int64_t until = t_sim_ns + static_cast<std::int64_t>(c.duration_s * 1e9);
  PtyPort* pty = c.stream == Stream::dvl ? nullptr : ptys_[static_cast<std::size_t>(c.stream)];
  switch (c.kind) {
    case FaultKind::garbage: inject_garbage(c, pty); break;
    case FaultKind::close: close_stream(c, pty, t_sim_ns, until); break;
    case FaultKind::cut:
      // Applied to the stream's next message (to_serial, to_dvl), which the cut splits.
      cut_next_for_s_[static_cast<std::size_t>(c.stream)] = c.duration_s;
      std::fprintf(stderr, "navsim emulate: control: %s to be cut inside its next message, then closed for %g s\n",
                   name, c.duration_s);
      break;
    case FaultKind::lock_loss:
      lock_lost_from_ns_ = t_sim_ns;
      lock_lost_until_ns_ = until;
      std::fprintf(stderr, "navsim emulate: control: DVL bottom lock lost at t = %.3f s for %g s\n", t_sim_ns * 1e-9,
                   c.duration_s);
      break;
  }
}

void FaultInjector::inject_garbage(const ControlCommand& c, PtyPort* pty) {
  if (pty) {
    pty->write(noise_bytes(c.count, noise_seed_++));
  } else {
    for (std::uint64_t i = 0; i < c.count; ++i) dvl_.broadcast("{\"type\":\"velocity\",\"data\":{\"vx\":0.1,\"vy\":\n");
  }
  std::fprintf(stderr, "navsim emulate: control: injected %llu %s of garbage into %s\n",
               static_cast<unsigned long long>(c.count), pty ? "bytes" : "lines", to_string(c.stream));
}

void FaultInjector::close_stream(const ControlCommand& c, PtyPort* pty, std::int64_t t_sim_ns, std::int64_t until) {
  if (pty) {
    pty->hang_up();
    pty_closed_until_[static_cast<std::size_t>(c.stream)] = until;
  } else {
    dvl_.stop();
    dvl_stopped_until_ = until;
  }
  std::fprintf(stderr, "navsim emulate: control: %s closed at t = %.3f s for %g s\n", to_string(c.stream),
               t_sim_ns * 1e-9, c.duration_s);
}

void FaultInjector::end_faults(std::int64_t t_sim_ns) {
  for (std::size_t i = 0; i < ptys_.size(); ++i) {
    if (pty_closed_until_[i] < 0 || t_sim_ns < pty_closed_until_[i]) continue;
    if (ptys_[i]->reopen()) {
      pty_closed_until_[i] = -1;
      std::fprintf(stderr, "navsim emulate: control: %s back at t = %.3f s on %s\n", ptys_[i]->link_path().c_str(),
                   t_sim_ns * 1e-9, ptys_[i]->slave_path().c_str());
    }
  }
  if (dvl_stopped_until_ >= 0 && t_sim_ns >= dvl_stopped_until_) {
    const std::string why = dvl_.restart();
    if (why.empty()) {
      dvl_stopped_until_ = -1;
      std::fprintf(stderr, "navsim emulate: control: DVL listening again on 127.0.0.1:%u at t = %.3f s\n", dvl_.port(),
                   t_sim_ns * 1e-9);
    } else if (dvl_restart_failures_++ == 0) {
      std::fprintf(stderr, "navsim emulate: control: DVL cannot listen again on 127.0.0.1:%u: %s (retrying)\n",
                   dvl_.port(), why.c_str());
    }
  }
}

void FaultInjector::to_serial(Stream s, PtyPort& port, std::span<const std::uint8_t> msg) {
  double& cut_s = cut_next_for_s_[static_cast<std::size_t>(s)];
  if (cut_s < 0.0 || !port.is_open()) return port.write(msg);
  port.cut(msg.first(msg.size() / 2));
  const std::int64_t t_sim_ns = clock_.sim_now_ns();
  pty_closed_until_[static_cast<std::size_t>(s)] = t_sim_ns + static_cast<std::int64_t>(cut_s * 1e9);
  std::fprintf(stderr, "navsim emulate: control: %s cut after %zu of %zu bytes at t = %.3f s for %g s\n", to_string(s),
               msg.size() / 2, msg.size(), t_sim_ns * 1e-9, cut_s);
  cut_s = -1.0;
}

void FaultInjector::to_dvl(std::string_view line) {
  double& cut_s = cut_next_for_s_[static_cast<std::size_t>(Stream::dvl)];
  if (cut_s < 0.0 || !dvl_.listening()) return dvl_.broadcast(line);
  dvl_.cut(line.substr(0, line.size() / 2));
  const std::int64_t t_sim_ns = clock_.sim_now_ns();
  dvl_stopped_until_ = t_sim_ns + static_cast<std::int64_t>(cut_s * 1e9);
  std::fprintf(stderr, "navsim emulate: control: dvl cut after %zu of %zu bytes at t = %.3f s for %g s\n",
               line.size() / 2, line.size(), t_sim_ns * 1e-9, cut_s);
  cut_s = -1.0;
}

}  // namespace sim::emulate
