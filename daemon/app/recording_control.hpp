// SPDX-License-Identifier: Apache-2.0
// The raw-data recording as the daemon drives it: started at boot or by `navctl record start`,
// stopped by `record stop`, a new file on SIGHUP; each file begins with recording_prologue()'s
// markers; commands are recorded so that a replay takes the same decisions at the same points.
// The recorder's disk I/O runs on its own thread: this one only queues.
#pragma once
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <thread>

#include <boost/asio/io_context.hpp>

#include "daemon/app/stored_calibration.hpp"
#include "daemon/app/time_base.hpp"
#include "daemon/config/options.hpp"
#include "daemon/control/control_handler.hpp"
#include "daemon/core/nav_thread.hpp"
#include "daemon/record/async_recorder.hpp"
#include "daemon/state/health.hpp"
#include "daemon/state/snapshot.hpp"

namespace navd {

class RecordingControl {
 public:
  static constexpr std::uint16_t kCommandSource = 0xFFFF;  // recorder source id of command markers
  using UtcNow = std::function<std::optional<std::int64_t>()>;
  using SaveChannels = std::function<void(nav::NavigatorState&)>;

  /// `start` holds the calibration navd runs with (its current entry), read at each file's start.
  RecordingControl(boost::asio::io_context& io, const DaemonConfig& cfg, const TimeBase& time,
                   record::AsyncRecorder& recorder, NavThread& nav, const StartCalibration& start, UtcNow utc_now)
      : io_(io), cfg_(cfg), time_(time), recorder_(recorder), nav_(nav), start_(start), utc_now_(std::move(utc_now)) {}

  bool recording() const { return recorder_.recording(); }
  /// Starts a recording without waiting for the disk; `then` (on the I/O thread) hears whether
  /// the first file was made.
  void start(std::function<void(bool ok)> then = {});
  /// Ends the current file and starts a new recording (SIGHUP), when recording.
  void new_file();
  void close() { recorder_.close(); }
  /// record.start / record.stop.
  void command(const protocol::Request& request, ReplyCallback done);
  /// A command sent to the engine at `t_ns`, recorded when recording.
  void record_command(std::int64_t t_ns, const protocol::Request& request);
  /// The prologue of the next rotated file: the calibration and the filter's state of now. Also
  /// completes a file's exact checkpoint (begin_checkpoint) once the navigation thread holds it,
  /// and begins one when the recorder has rotated to a new file. Called at 10 Hz.
  void update_prologue(const NavSnapshot& s);
  /// What saves the sensor channels' and clocks' state (LiveSensors::save_state); without it the
  /// files carry only the version-1 checkpoint.
  void set_channel_state(SaveChannels save) { save_channels_ = std::move(save); }
  void flush();
  void fill(RecordingHealth& h) const;

 private:
  boost::asio::io_context& io_;
  const DaemonConfig& cfg_;
  const TimeBase& time_;
  record::AsyncRecorder& recorder_;
  NavThread& nav_;
  const StartCalibration& start_;
  UtcNow utc_now_;
  /// The exact checkpoint of a file (state_marker.hpp): the cut marker (channels, now) and a
  /// request to the navigation thread, whose answer becomes the state marker.
  void begin_checkpoint();
  /// The navigation thread's answer to the state marker, on a thread of its own.
  void serialize_checkpoint(EngineState st, const nav::Solution& sol);
  SaveChannels save_channels_;
  std::uint64_t cut_id_ = 0;
  bool checkpoint_pending_ = false;
  std::uint64_t file_generation_ = 0;        ///< bumped at every new file
  std::uint64_t checkpoint_generation_ = 0;  ///< the file the pending checkpoint is for
  std::string file_;           ///< the recorder's file when last seen
  bool file_expected_ = false;  ///< start() asked for a new file: its checkpoint is begun already
  std::jthread serializer_;     ///< the latest serialization (joined before the next and at the end)
};

}  // namespace navd
