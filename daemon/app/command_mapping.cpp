// SPDX-License-Identifier: Apache-2.0
#include "daemon/app/command_mapping.hpp"

#include "nav/config.hpp"

namespace navd {

std::optional<EngineCommandBody> engine_command_for(const protocol::Request& r) {
  using protocol::Command;
  switch (r.cmd) {
    case Command::calibration_start: return CmdCalibrationStart{};
    case Command::calibration_abort: return CmdCalibrationAbort{};
    case Command::calibration_reject: return CmdCalibrationReject{};
    case Command::calibration_accept: return CmdCalibrationAccept{r.accept.only, r.accept.force};
    case Command::calibration_set_stored: {
      nav::DvlCalibration c;
      const auto& v = r.set_stored.calibration;
      for (int i = 0; i < 3; ++i) c.misalignment_rad[i] = v.misalignment_deg[static_cast<std::size_t>(i)] * nav::kDegToRad;
      c.scale_factor = v.scale_factor;
      if (r.set_stored.sigma_misalignment_deg)
        for (int i = 0; i < 3; ++i)
          c.sigma_misalignment_rad[i] = (*r.set_stored.sigma_misalignment_deg)[static_cast<std::size_t>(i)] * nav::kDegToRad;
      if (r.set_stored.sigma_scale_factor) c.sigma_scale_factor = *r.set_stored.sigma_scale_factor;
      return CmdSetStored{c};
    }
    case Command::alignment_restart: return CmdRestartAlignment{};
    default: return std::nullopt;
  }
}

std::string command_marker(const protocol::Request& r) { return "cmd " + protocol::request_line(r); }

std::optional<protocol::Request> parse_command_marker(std::string_view text) {
  if (text.substr(0, 4) != "cmd ") return std::nullopt;
  std::string line(text.substr(4));
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
  protocol::ParsedRequest p = protocol::parse_request(line);
  return p.request;
}

}  // namespace navd
