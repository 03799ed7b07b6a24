// SPDX-License-Identifier: Apache-2.0
// A scripted calibration as navd would report it, for the TUI tests: pre-checks failing one by
// one (alignment, GNSS, bottom lock), collecting over a starboard loop, a port loop with a GNSS
// outage, a straight leg and a speed change, then converged with roll not excited. Values are
// deterministic; they only need to look like navd's (docs/protocol.md), not be a simulation; the
// instructions are navd's own (code and text from nav's calibration manager).
#pragma once
#include <string>
#include <vector>

#include "protocol/status.hpp"

namespace navd::tui::test {

/// Solution time between two telemetry lines of the script.
inline constexpr double kScriptStep_s = 4.0;

struct ScriptedRun {
  std::vector<protocol::Status> lines;
  std::size_t first_collecting = 0;  ///< index of the first collecting line
  std::size_t first_port_loop = 0;
  std::size_t first_paused = 0;
  std::size_t first_converged = 0;
};

ScriptedRun scripted_calibration();
/// One status at the given index's phase, for unit tests that need a single snapshot.
protocol::Status converged_status();
/// The telemetry file: one `navctl watch --json` line per status.
void write_telemetry(const std::vector<protocol::Status>& lines, const std::string& path);

}  // namespace navd::tui::test
