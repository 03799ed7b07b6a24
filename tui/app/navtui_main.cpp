// SPDX-License-Identifier: Apache-2.0
// navtui: the calibration pilot's terminal UI (docs/tui.md). One poll() loop over the
// keyboard and navd's socket (or a replay), one batched redraw per frame at 4 Hz.
#include <csignal>
#include <poll.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <optional>

#include "protocol/request.hpp"
#include "tui/app/options.hpp"
#include "tui/client/replay_source.hpp"
#include "tui/client/reply_notice.hpp"
#include "tui/client/socket_client.hpp"
#include "tui/model/view_model.hpp"
#include "tui/render/render_frame.hpp"
#include "tui/render/terminal.hpp"

namespace {

using navd::tui::Action;
using Clock = std::chrono::steady_clock;
constexpr std::chrono::milliseconds kFramePeriod{250};  // 4 Hz (docs/tui.md, "Over ssh")

struct App {
  navd::tui::Options opt;
  std::unique_ptr<navd::tui::SocketClient> client;
  std::optional<navd::tui::ReplaySource> replay;
  std::optional<navd::protocol::Status> status;
  navd::tui::PlotStore store;
  navd::tui::UiState ui;

  navd::tui::Connection connection() const { return client ? client->connection() : replay->connection(); }

  void take(navd::protocol::Status s) {
    navd::tui::append(store, s);
    status = std::move(s);
  }

  void poll_sources(Clock::time_point now, bool utf8) {
    if (client) {
      if (auto h = client->take_history()) navd::tui::restore(store, *h);
      if (auto s = client->take_status()) take(std::move(*s));
      while (auto r = client->take_reply()) ui.notice = navd::tui::notice_for_reply(r->cmd, r->reply, utf8);
    } else {
      for (auto& s : replay->due(now)) take(std::move(s));
    }
    navd::tui::follow(ui, status ? &*status : nullptr);
  }

  void send(navd::protocol::Command cmd, const navd::protocol::AcceptArgs& accept) {
    navd::protocol::Request r;
    r.cmd = cmd;
    r.accept = accept;
    std::string why;
    std::int64_t id = 0;
    if (client->send(r, why, id)) ui.notice = navd::tui::Notice{std::string("sent ") + navd::protocol::to_string(cmd) + ", waiting for navd", navd::tui::Style::dim};
    else ui.notice = navd::tui::Notice{std::string(navd::protocol::to_string(cmd)) + " not sent: " + why, navd::tui::Style::bad};
  }

  /// False when the pilot quits.
  bool act(const Action& a, Clock::time_point now) {
    using K = Action::Kind;
    switch (a.kind) {
      case K::quit: return false;
      case K::accept: if (client) send(navd::protocol::Command::calibration_accept, a.accept); break;
      case K::reject: if (client) send(navd::protocol::Command::calibration_reject, {}); break;
      case K::restart: if (client) send(navd::protocol::Command::calibration_start, {}); break;
      case K::replay_toggle_pause: if (replay) replay->toggle_pause(now); break;
      case K::replay_step:
        if (replay && replay->paused())
          if (auto s = replay->step()) take(std::move(*s));
        break;
      case K::none: break;
    }
    return true;
  }
};

/// SIGTERM/SIGINT/SIGHUP: leave the loop so the terminal is restored (endwin), never left raw.
volatile std::sig_atomic_t g_stop = 0;
void on_stop_signal(int) { g_stop = 1; }

int run(App& app) {
  navd::tui::Terminal term(app.opt.force_ascii);
  struct sigaction sa{};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  for (int sig : {SIGTERM, SIGINT, SIGHUP}) sigaction(sig, &sa, nullptr);
  auto last_frame = Clock::now() - kFramePeriod;
  bool dirty = true;
  while (!g_stop) {
    const auto now = Clock::now();
    std::chrono::milliseconds wait = kFramePeriod - std::chrono::duration_cast<std::chrono::milliseconds>(now - last_frame);
    if (app.client) wait = std::min(wait, app.client->tick(now));
    else wait = std::min(wait, app.replay->until_next(now));
    wait = std::clamp(wait, std::chrono::milliseconds(0), kFramePeriod);

    pollfd fds[2] = {{STDIN_FILENO, POLLIN, 0}, {-1, 0, 0}};
    if (app.client && app.client->fd() >= 0) fds[1] = {app.client->fd(), app.client->poll_events(), 0};
    ::poll(fds, 2, static_cast<int>(wait.count()));  // EINTR (SIGWINCH): just go round
    const auto t = Clock::now();
    if (app.client) app.client->on_ready(fds[1].fd >= 0 ? fds[1].revents : 0, t);

    // Drain the keys (and queued resizes) before drawing (docs/tui.md, mtr).
    while (auto k = term.read_key()) {
      dirty = true;
      if (k->resize) continue;
      const Action a = navd::tui::handle_key(app.ui, k->code, app.status ? &*app.status : nullptr, app.connection());
      if (!app.act(a, t)) return 0;
    }
    app.poll_sources(t, term.caps().utf8);
    if (dirty || t - last_frame >= kFramePeriod) {
      navd::tui::ViewInputs in;
      in.status = app.status ? &*app.status : nullptr;
      in.store = &app.store;
      in.width = term.width();
      in.height = term.height();
      in.caps = term.caps();
      in.ui = &app.ui;
      in.conn = app.connection();
      in.now_unix_s = static_cast<double>(std::time(nullptr));
      navd::tui::render_frame(navd::tui::build_frame(in), term.caps());
      last_frame = t;
      dirty = false;
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  auto parsed = navd::tui::parse_options(args, std::getenv("NAVD_SOCKET"));
  if (!parsed) {
    std::fprintf(stderr, "navtui: %s\n%s", parsed.error().c_str(), navd::tui::usage().c_str());
    return 2;
  }
  App app;
  app.opt = parsed.value();
  if (app.opt.help) {
    std::fputs(navd::tui::usage().c_str(), stdout);
    return 0;
  }
  if (app.opt.version) {
    std::printf("navtui %s\n", NAVD_VERSION);
    return 0;
  }
  if (!isatty(STDIN_FILENO) || !isatty(STDOUT_FILENO)) {
    std::fprintf(stderr, "navtui: needs a terminal (for scripts use navctl)\n");
    return 2;
  }
  if (app.opt.replay_file) {
    auto r = navd::tui::ReplaySource::open(*app.opt.replay_file, app.opt.speed, Clock::now());
    if (!r) {
      std::fprintf(stderr, "navtui: %s\n", r.error().c_str());
      return 2;
    }
    app.replay.emplace(std::move(r).value());
    if (app.opt.start_paused) app.replay->toggle_pause(Clock::now());
  } else {
    app.client = std::make_unique<navd::tui::SocketClient>(app.opt.socket_path);
  }
  return run(app);
}
