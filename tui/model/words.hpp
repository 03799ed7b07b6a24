// SPDX-License-Identifier: Apache-2.0
// The calibration's codes in plain words for the pilot (docs/protocol.md lists the codes):
// reasons, verdicts, instructions, and what to do while the estimation is paused.
#pragma once
#include <string>

#include "tui/model/frame.hpp"

namespace navd::tui {

std::string reason_text(const std::string& reason);
/// "good", "improving", "poor", "not excited"; unknown codes as they are.
std::string verdict_text(const std::string& verdict);
Style verdict_style(const std::string& verdict);
/// A short tag readable without colour: [ok] [..] [!!] [--].
std::string verdict_tag(const std::string& verdict);
/// The instruction's text, or a fallback from its code when navd sent none.
std::string instruction_text(const std::string& code, const std::string& text);
/// Why the estimation is paused and what the pilot should do; "" when the reason is not a pause.
std::string pause_advice(const std::string& reason);
std::string phase_text(const std::string& phase);
/// The calibration state in words ("waiting for the pre-checks" for waiting_for_preconditions).
std::string state_text(const std::string& state);
std::string mode_text(const std::string& mode);

}  // namespace navd::tui
