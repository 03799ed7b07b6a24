// SPDX-License-Identifier: Apache-2.0
#include "tui/client/reply_notice.hpp"

#include "protocol/parameters.hpp"
#include "protocol/status_json.hpp"
#include "tui/model/format.hpp"

namespace navd::tui {

namespace {

// The accept's result (daemon: saved, save_error, accepted [names], stored {misalignment_deg,
// scale_factor}); anything missing is simply not mentioned.
std::string accepted_text(const nlohmann::json& r, bool utf8) {
  std::string names;
  if (r.contains("accepted") && r["accepted"].is_array())
    for (const auto& n : r["accepted"])
      if (n.is_string()) {
        const auto i = protocol::parameter_index(n.get<std::string>());
        names += (names.empty() ? "" : ", ") + (i ? param_symbol(static_cast<std::size_t>(*i), utf8) : n.get<std::string>());
      }
  std::string stored;
  if (r.contains("stored") && r["stored"].is_object()) {
    const auto& s = r["stored"];
    if (s.contains("misalignment_deg") && s["misalignment_deg"].is_array() && s["misalignment_deg"].size() == 3)
      for (std::size_t i = 0; i < 3; ++i)
        if (s["misalignment_deg"][i].is_number())
          stored += param_symbol(i, utf8) + " " + param_value(i, s["misalignment_deg"][i].get<double>(), utf8, true) + " ";
    if (s.contains("scale_factor") && s["scale_factor"].is_number()) stored += "k " + param_value(3, s["scale_factor"].get<double>(), utf8, true);
  }
  return "accepted " + (names.empty() ? std::string("(none listed)") : names) + (stored.empty() ? "" : "; stored now " + stored);
}

}  // namespace

Notice notice_for_reply(protocol::Command cmd, const protocol::Reply& reply, bool utf8) {
  const std::string what = protocol::to_string(cmd);
  if (!reply.ok) return {what + " refused: " + reply.error, Style::bad};
  const nlohmann::json& r = reply.result;
  if (cmd == protocol::Command::calibration_accept) {
    const bool saved = r.contains("saved") && r["saved"].is_boolean() && r["saved"].get<bool>();
    if (r.contains("saved") && !saved) {
      const std::string err = r.contains("save_error") && r["save_error"].is_string() ? r["save_error"].get<std::string>() : "unknown error";
      return {accepted_text(r, utf8) + " but NOT saved: " + err, Style::bad};
    }
    return {accepted_text(r, utf8) + (saved ? " (saved to the calibration file)" : ""), Style::ok};
  }
  if (cmd == protocol::Command::calibration_reject) return {"rejected: the stored calibration is restored", Style::ok};
  if (cmd == protocol::Command::calibration_start) return {"calibration restarted from the prior", Style::ok};
  return {what + " done", Style::ok};
}

}  // namespace navd::tui
