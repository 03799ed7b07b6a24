// SPDX-License-Identifier: Apache-2.0
// `navd --replay FILE... [--speed N|max]`: a recording through the very same sensor channels
// (parsers, clock model, bridges) and navigation engine as the live daemon, on one thread. At
// max speed it is deterministic: two replays give byte-identical NMEA output and identical final
// solutions. A truncated or corrupted log replays up to the damage and says where.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "daemon/config/options.hpp"
#include "daemon/core/nav_input.hpp"
#include "daemon/record/log_reader.hpp"
#include "nav/navigator_state.hpp"

namespace navd {

class NavEngine;

struct ReplayOptions {
  std::vector<std::string> files;   ///< recording files (or directories of them), in order
  double speed = 0.0;               ///< 0 = as fast as possible
  std::string nmea_out;             ///< write the first output's NMEA stream here ("" = none)
  std::string json_out;             ///< the final summary as JSON here ("" = stdout)
};

/// Returns the exit code: 0 replayed (damage is reported but not fatal), 1 nothing readable,
/// 78 the recorded configuration is unusable.
int run_replay(const ReplayOptions& opt);

/// What a replay's user (navd --replay, navpost) hooks into; every member may be empty.
struct ReplayHooks {
  std::function<void(NavEngine&, const DaemonConfig&)> engine_ready;  ///< built, before the first record
  std::function<void(const ImuInput&, NavEngine&)> after_imu;       ///< after each IMU step
  std::function<void(std::int64_t t_mono_ns)> before_record;        ///< pacing
  /// Before each record, with what saves the sensor channels' state at that boundary (the part
  /// of a checkpoint the I/O thread takes at a recording's cut: EngineState::channels).
  std::function<void(const std::function<void(nav::NavigatorState&)>& save_channels)> at_record_boundary;
  /// Every few thousand records: bytes read so far of all files' bytes.
  std::function<void(std::uint64_t done_bytes, std::uint64_t total_bytes)> progress;
  std::function<void(const NavEngine&)> finished;                   ///< after the last record
};

struct ReplayFeedResult {
  int exit_code = 0;  ///< as run_replay's
  std::uint64_t records = 0, imu_samples = 0, commands = 0, unknown_sources = 0;
  std::uint64_t stream_breaks = 0;  ///< recorded transport reopens, each replayed as a break
  std::vector<record::LogDamage> damage;
  std::uint64_t total_bytes = 0;  ///< of all the files
};

/// The recording fed through the configured sensor channels into a NavEngine exactly as
/// run_replay does. `config_path` non-empty: that navd.toml instead of the recording's own.
ReplayFeedResult replay_feed(const std::vector<std::string>& files, const std::string& config_path,
                             ReplayHooks& hooks);

/// Files and directories of navd-*.navlog files, expanded in order.
std::vector<std::string> expand_recording_paths(const std::vector<std::string>& in);

}  // namespace navd
