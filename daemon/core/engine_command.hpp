// SPDX-License-Identifier: Apache-2.0
// Commands the I/O thread sends the navigation engine, and the engine's replies. Fixed-size
// values (no heap) so they travel through SpscQueue without allocating.
#pragma once
#include <array>
#include <cstdint>
#include <cstdio>
#include <variant>

#include "nav/calibration_manager.hpp"
#include "nav/time.hpp"

namespace navd {

struct CmdCalibrationStart {};
struct CmdCalibrationAbort {};
struct CmdCalibrationReject {};
struct CmdCalibrationAccept {
  std::array<bool, 4> which{true, true, true, true};  ///< alpha, beta, gamma, k
  bool force = false;
};
struct CmdSetStored {
  nav::DvlCalibration calibration;
};
struct CmdRestartAlignment {};
/// Continue a calibration from a checkpoint written before a restart.
struct CmdCalibrationResume {
  nav::CalibrationResume resume;
};

using EngineCommandBody = std::variant<CmdCalibrationStart, CmdCalibrationAbort, CmdCalibrationReject,
                                       CmdCalibrationAccept, CmdSetStored, CmdRestartAlignment, CmdCalibrationResume>;

struct EngineCommand {
  std::uint64_t id = 0;   ///< echoed in the reply
  nav::Time t_rx;         ///< applied after the first IMU sample at or past this time
  EngineCommandBody body;
};

const char* command_name(const EngineCommandBody& b);

struct EngineReply {
  std::uint64_t id = 0;
  bool ok = false;
  std::array<char, 160> reason{};  ///< NUL-terminated; empty when ok
  bool has_accept = false;         ///< an accepted calibration to persist
  nav::AcceptResult accept;
  nav::DvlCalibration stored;      ///< the stored calibration after the command

  void set_reason(const char* text) { std::snprintf(reason.data(), reason.size(), "%s", text); }
};

}  // namespace navd
