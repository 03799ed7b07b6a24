// SPDX-License-Identifier: Apache-2.0
// The calibration in progress, checkpointed to <state_directory>/calibration-checkpoint.toml
// every few seconds so that a navd restart (watchdog, crash, power) can continue it. Written
// atomically (temp file, fsync, rename, fsync of the directory): a kill at any instant leaves
// the previous checkpoint or the new one. Radians inside and in the file (it is read back by
// navd only, and must round-trip exactly).
//
// File layout:
//   format = "navd.calibration-checkpoint.v1"
//   written_unix_ns = <CLOCK_REALTIME at write>   the age, across a reboot too
//   [estimate]  misalignment_rad = [a, b, g]  sigma_misalignment_rad = [...]
//               scale_factor = k  sigma_scale_factor = s
//   [manoeuvre] elapsed_s, collecting_s, distance_m, heading_turned_rad, port_turned_rad,
//               starboard_turned_rad, loops, straight_legs, min_speed_mps, max_speed_mps, gaps
//   convergence_time_s
//   [window]    samples = [[alpha_rad, beta_rad, gamma_rad, k], ...]   the stability window,
//               oldest first (v2; absent in v1: the window starts over)
//   [history]   generation, started_t_s, period_s, truncated, resumed_t_s (optional),
//               origin = [lat_deg, lon_deg, h_m],
//               samples = [[t_s, alpha_deg, sigma, beta_deg, sigma, gamma_deg, sigma, k, sigma], ...],
//               track = [[t_s, north_m, east_m, heading_deg], ...]
//               the plots' history in the protocol's units (v2, optional)
//   [end] complete = true     last: a file cut short is detected by its absence
// v1 files (no window, no history) are still read and resumed.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "nav/calibration_manager.hpp"
#include "protocol/history.hpp"

namespace navd::record {

inline constexpr std::string_view kCheckpointFileName = "calibration-checkpoint.toml";
inline constexpr std::string_view kCheckpointFormat = "navd.calibration-checkpoint.v2";
inline constexpr std::string_view kCheckpointFormatV1 = "navd.calibration-checkpoint.v1";

struct CalibrationCheckpoint {
  std::int64_t written_unix_ns = 0;  ///< CLOCK_REALTIME when written
  nav::CalibrationResume resume;     ///< resume.window: the stability window
  std::optional<protocol::History> history;  ///< the plots' history (daemon/control/calibration_history.hpp)
};

enum class CheckpointLoad : std::uint8_t { none, loaded, stale, corrupt };
const char* to_string(CheckpointLoad l);

struct CheckpointLoadResult {
  CheckpointLoad status = CheckpointLoad::none;
  std::optional<CalibrationCheckpoint> checkpoint;  ///< only when loaded
  std::string message;                              ///< what was found and why it is (not) used
};

/// <state_directory>/calibration-checkpoint.toml.
std::string checkpoint_path(const std::string& state_directory);

std::string checkpoint_to_toml(const CalibrationCheckpoint& c);
/// The same with the history given apart (null: none); c.history is not read.
std::string checkpoint_to_toml(const CalibrationCheckpoint& c, const protocol::History* history);
/// Parses a checkpoint; nullopt with the reason in `error` when anything is missing or wrong.
std::optional<CalibrationCheckpoint> checkpoint_from_toml(std::string_view text, std::string* error);

/// Atomic write; returns the error text, empty on success. Never throws.
std::string save_checkpoint(const std::string& path, const CalibrationCheckpoint& c);
/// The same with the history given apart (null: none); c.history is not read.
std::string save_checkpoint(const std::string& path, const CalibrationCheckpoint& c, const protocol::History* history);
/// Reads the checkpoint and takes it only if written at most `max_age_s` before `now_unix_ns`
/// (and not in the future by more than a clock step's worth).
CheckpointLoadResult load_checkpoint(const std::string& path, std::int64_t now_unix_ns, double max_age_s);
/// Removes the checkpoint (the calibration ended); true if none is left. Never throws.
bool remove_checkpoint(const std::string& path, std::string* error);

/// CLOCK_REALTIME now, ns since 1970.
std::int64_t unix_now_ns();

}  // namespace navd::record
