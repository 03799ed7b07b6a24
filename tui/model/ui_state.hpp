// SPDX-License-Identifier: Apache-2.0
// The pilot's side of navtui: which screen and wizard step is shown, the accept toggles, the
// pending confirmation, help, and the last notice; changed only by keys and by the calibration
// state (the wizard follows the calibration unless the pilot looks elsewhere). Pure.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "protocol/request.hpp"
#include "protocol/status.hpp"
#include "tui/model/frame.hpp"

namespace navd::tui {

enum class Screen { overview, wizard };
enum class Step { prechecks = 1, manoeuvre = 2, convergence = 3, decision = 4 };
enum class Confirm { none, accept, force_accept, reject, restart };

/// Keys the model understands; printable keys are their character.
inline constexpr int kKeyLeft = 0x1001;
inline constexpr int kKeyRight = 0x1002;
inline constexpr int kKeyEnter = '\n';
inline constexpr int kKeyEscape = 27;

struct Notice {
  std::string text;
  Style style = Style::normal;
};

/// Where the data come from and whether commands may be sent.
struct Connection {
  enum class State { connecting, connected, reconnecting, replay, replay_ended } state = State::connecting;
  std::string source;              ///< socket path or replay file
  std::string detail;              ///< why not connected, the retry delay, the replay position
  bool read_only = false;
  std::string read_only_reason;    ///< shown to the pilot
};

struct UiState {
  Screen screen = Screen::wizard;
  Step step = Step::prechecks;
  std::string followed_state;      ///< the calibration state the step last followed
  std::uint64_t followed_generation = 0;
  double followed_uptime_s = protocol::kUnknown;  ///< navd's uptime in the last telemetry (a restart goes back)
  std::array<bool, 4> accept{false, false, false, false};  ///< alpha, beta, gamma, k
  bool accept_touched = false;     ///< the pilot chose; otherwise the toggles follow the verdicts
  Confirm confirm = Confirm::none;
  bool help = false;
  std::optional<Notice> notice;
  bool replay_paused = false;
};

struct Action {
  enum class Kind { none, quit, accept, reject, restart, replay_toggle_pause, replay_step } kind = Kind::none;
  protocol::AcceptArgs accept;     ///< Kind::accept
};

/// Follow the calibration: a change of state moves the wizard to the step that state needs; a
/// new generation resets the accept toggles; untouched toggles follow the verdicts; navd's
/// uptime going back (a restart) is said, with the calibration it lost.
void follow(UiState& ui, const protocol::Status* status);
/// One key press; writes only after a confirmation, never in read-only mode.
Action handle_key(UiState& ui, int key, const protocol::Status* status, const Connection& conn);
/// The wizard step a calibration state calls for.
Step step_for_state(const std::string& calibration_state);
/// The toggles a pilot would start from: the converged (good) parameters that were excited.
std::array<bool, 4> default_accept(const protocol::CalibrationInfo& c);

}  // namespace navd::tui
