// SPDX-License-Identifier: Apache-2.0
#include "tui/model/ui_state.hpp"

#include <cmath>

#include "protocol/parameters.hpp"

namespace navd::tui {

Step step_for_state(const std::string& s) {
  if (s == "collecting") return Step::manoeuvre;
  if (s == "converged") return Step::convergence;
  return Step::prechecks;
}

std::array<bool, 4> default_accept(const protocol::CalibrationInfo& c) {
  std::array<bool, 4> a{false, false, false, false};
  for (const protocol::CalibrationParameter& p : c.parameters) {
    const auto i = protocol::parameter_index(p.name);
    if (i) a[static_cast<std::size_t>(*i)] = p.verdict == "good" && !p.excluded;
  }
  return a;
}

void follow(UiState& ui, const protocol::Status* status) {
  if (!status) return;
  const protocol::CalibrationInfo& c = status->calibration;
  // navd keeps a running calibration and its history in memory only (docs/protocol.md,
  // "History"): after a restart the plots are empty and the pilot must know why.
  bool restarted = false;
  if (std::isfinite(status->uptime_s)) {
    restarted = std::isfinite(ui.followed_uptime_s) && status->uptime_s < ui.followed_uptime_s;
    if (restarted) {
      const bool was_running = ui.followed_state == "waiting_for_preconditions" || ui.followed_state == "collecting" ||
                               ui.followed_state == "converged";
      ui.notice = Notice{was_running ? "navd restarted: the calibration in progress was lost with it" : "navd restarted", Style::warn};
    }
    ui.followed_uptime_s = status->uptime_s;
  }
  if (c.generation != ui.followed_generation) {
    ui.followed_generation = c.generation;
    ui.accept_touched = false;
  }
  if (!ui.accept_touched) ui.accept = default_accept(c);
  if (c.state != ui.followed_state) {
    // Converged -> idle is an accept or reject: stay on the decision, where its result, the
    // stored calibration and the history are.
    const bool decided = !restarted && ui.followed_state == "converged" && c.state == "idle";
    // A pilot deciding stays on the decision while the calibration goes on: near the threshold
    // the verdict can flip between converged and collecting (hysteresis), and the decision
    // shows that state itself; being moved away mid-decision loses the toggles' context.
    const bool deciding = !restarted && ui.screen == Screen::wizard && ui.step == Step::decision &&
                          (c.state == "converged" || c.state == "collecting");
    ui.followed_state = c.state;
    if (!deciding) ui.step = decided ? Step::decision : step_for_state(c.state);
    // A confirmation was for what the pilot saw; the calibration moved on underneath it.
    if (ui.confirm == Confirm::accept || ui.confirm == Confirm::force_accept) {
      ui.confirm = Confirm::none;
      ui.notice = Notice{"calibration state changed: confirm again", Style::warn};
    }
  }
}

namespace {

Action ask(UiState& ui, Confirm what, const Connection& conn) {
  if (conn.read_only) {
    ui.notice = Notice{"read-only: " + conn.read_only_reason, Style::warn};
    return {};
  }
  if (conn.state != Connection::State::connected) {
    ui.notice = Notice{"not connected to navd: nothing can be sent", Style::warn};
    return {};
  }
  ui.confirm = what;
  return {};
}

Action confirmed(UiState& ui) {
  Action a;
  switch (ui.confirm) {
    case Confirm::accept:
    case Confirm::force_accept:
      a.kind = Action::Kind::accept;
      a.accept.only = ui.accept;
      a.accept.force = ui.confirm == Confirm::force_accept;
      break;
    case Confirm::reject: a.kind = Action::Kind::reject; break;
    case Confirm::restart: a.kind = Action::Kind::restart; break;
    case Confirm::none: break;
  }
  ui.confirm = Confirm::none;
  return a;
}

void toggle(UiState& ui, std::size_t i) {
  ui.accept[i] = !ui.accept[i];
  ui.accept_touched = true;
}

}  // namespace

Action handle_key(UiState& ui, int key, const protocol::Status* status, const Connection& conn) {
  if (ui.confirm != Confirm::none) {
    if (key == 'y' || key == 'Y') return confirmed(ui);
    if (key == 'n' || key == 'N' || key == kKeyEscape || key == 'q') {
      ui.confirm = Confirm::none;
      ui.notice = Notice{"cancelled: nothing was sent", Style::normal};
    }
    return {};
  }
  if (ui.help) {
    ui.help = false;
    if (key == '?' || key == kKeyEscape) return {};
  }
  const bool replay = conn.state == Connection::State::replay || conn.state == Connection::State::replay_ended;
  switch (key) {
    case 'q': return {Action::Kind::quit, {}};
    case '?': ui.help = true; return {};
    case 'o': ui.screen = Screen::overview; return {};
    case 'w': ui.screen = Screen::wizard; return {};
    case '1': case '2': case '3': case '4':
      ui.screen = Screen::wizard;
      ui.step = static_cast<Step>(key - '0');
      return {};
    case kKeyLeft:
      if (ui.screen == Screen::wizard && ui.step != Step::prechecks) ui.step = static_cast<Step>(static_cast<int>(ui.step) - 1);
      return {};
    case kKeyRight:
      if (ui.screen == Screen::wizard && ui.step != Step::decision) ui.step = static_cast<Step>(static_cast<int>(ui.step) + 1);
      return {};
    case 's': return ask(ui, Confirm::restart, conn);
    case ' ': if (replay) return {Action::Kind::replay_toggle_pause, {}}; return {};
    case 'n': if (replay) return {Action::Kind::replay_step, {}}; return {};
    default: break;
  }
  if (ui.screen != Screen::wizard || ui.step != Step::decision) return {};
  switch (key) {
    case 'a': toggle(ui, 0); return {};
    case 'b': toggle(ui, 1); return {};
    case 'g': toggle(ui, 2); return {};
    case 'k': toggle(ui, 3); return {};
    case 'x': return ask(ui, Confirm::reject, conn);
    case kKeyEnter: case '\r': case 'F': {
      if (!status || status->calibration.parameters.empty()) {
        ui.notice = Notice{"no calibration estimate to accept yet", Style::warn};
        return {};
      }
      if (!(ui.accept[0] || ui.accept[1] || ui.accept[2] || ui.accept[3])) {
        ui.notice = Notice{"select at least one parameter to accept (keys a b g k)", Style::warn};
        return {};
      }
      // F: navd's force flag, accepted although not converged; its confirmation says why not.
      return ask(ui, key == 'F' ? Confirm::force_accept : Confirm::accept, conn);
    }
    default: return {};
  }
}

}  // namespace navd::tui
