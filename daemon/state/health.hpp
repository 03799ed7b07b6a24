// SPDX-License-Identifier: Apache-2.0
// The I/O thread's view of the system besides the navigation solution: sensors, time sync,
// outputs, recording, persistence. Filled on the I/O thread; turned into telemetry by
// daemon/control/status_builder.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "daemon/config/options.hpp"

namespace navd {

enum class TransportState : std::uint8_t { closed, open, reconnecting, replay };
const char* to_string(TransportState s);

struct SensorHealth {
  std::string name;
  SensorKind kind = SensorKind::imu;
  Protocol protocol = Protocol::nmea;
  TransportState state = TransportState::closed;
  double rate_hz = 0.0;         ///< messages per second over the last few seconds
  double age_s = -1.0;          ///< since the last good message (-1: never)
  bool stale = true;
  std::uint64_t messages = 0;   ///< good messages decoded
  std::uint64_t bytes = 0;
  std::uint64_t reopens = 0;
  std::vector<std::pair<std::string, std::uint64_t>> rejects;  ///< reason name -> count (non-zero only)
  std::uint64_t queue_overflows = 0;
  /// DVL only: the last velocity report's altitude above the bottom (-1: not reported) and
  /// whether it claimed bottom lock (velocity valid and altitude at least min_altitude_m).
  double altitude_m = -1.0;
  bool bottom_lock = false;
};

enum class SyncState : std::uint8_t { none, gnss, pps_gnss };
const char* to_string(SyncState s);  ///< "none", "gnss", "pps+gnss"

struct TimeSyncHealth {
  SyncState state = SyncState::none;
  double offset_s = 0.0;        ///< UTC - (monotonic + mapping) residual of the latest label
  double jitter_s = 0.0;        ///< rms of the labelling residuals
  double imu_drift_ppm = 0.0;   ///< IMU sample clock vs monotonic
  std::uint64_t pps_edges = 0;
  std::uint64_t pps_unlabelled = 0;   ///< edges without a GNSS second
  std::uint64_t seconds_without_edge = 0;
  std::uint64_t pps_rejected = 0;
  std::uint64_t imu_gaps = 0, imu_lost_samples = 0, imu_counter_resets = 0;
  double drift_ppm = 0.0;       ///< monotonic vs UTC (> 0: the monotonic clock runs fast)
  double imu_jitter_s = 0.0;    ///< rms of the IMU receive stamps about the fitted sample times
  bool utc_valid = false;       ///< a UTC mapping exists (possibly stale: see state)
  std::uint64_t pps_labelled = 0;     ///< edges labelled with a GNSS second
  std::uint64_t utc_jumps = 0;        ///< the receiver's time jumped (leap second, reset): re-anchored
};

struct OutputHealth {
  std::string name;
  NmeaSinkKind sink = NmeaSinkKind::udp;
  std::string endpoint;         ///< "udp 127.0.0.1:10110", "tcp :10110", "/dev/ttyS1"
  std::size_t clients = 0;      ///< tcp_server
  std::uint64_t sentences = 0, bytes = 0, dropped_clients = 0, errors = 0;
  std::uint64_t rejected_clients = 0;   ///< tcp_server: connections beyond max_clients, closed
  std::uint64_t dropped_bytes = 0;      ///< output not sent: sink closed, serial backlog full
  std::uint64_t refused_sentences = 0;  ///< the encoder refused a value (implausible, too long)
  bool open = false;                    ///< socket bound / serial port open
};

struct RecordingHealth {
  bool active = false;
  std::string file;
  std::uint64_t bytes = 0, records = 0, dropped = 0;
};

/// One calibration of the store's history (daemon/record/calibration_store.hpp), radians inside.
struct StoreEntryHealth {
  nav::DvlCalibration calibration;
  std::optional<std::int64_t> accepted_utc_ns;   ///< absent: UTC unknown when accepted
  std::array<bool, 4> accepted_parameters{true, true, true, true};  ///< alpha, beta, gamma, k
  std::string source;                            ///< accept | set
  bool has_window = false;
  bool window_utc = false;                       ///< the window in UTC ns, else monotonic ns
  std::int64_t window_start_ns = 0, window_end_ns = 0;
  bool has_manoeuvre = false;
  double distance_m = 0.0, duration_s = 0.0, loops = 0.0;
};

struct StoreHealth {
  bool loaded = false;          ///< a stored calibration was read
  std::string message;          ///< why not, or where from
  std::int64_t accepted_unix_s = 0;  ///< when the current one was accepted (0: never)
  std::size_t history = 0;
  std::vector<StoreEntryHealth> entries;  ///< the newest of the history, oldest first
};

struct DaemonHealth {
  std::vector<SensorHealth> sensors;
  TimeSyncHealth time_sync;
  std::vector<OutputHealth> outputs;
  RecordingHealth recording;
  StoreHealth store;
  std::vector<std::string> warnings;  ///< plain words, for the crew
  /// Commands refused because the replies of earlier ones were not taken yet (never executed).
  std::uint64_t reply_overflows = 0;
  double uptime_s = 0.0;
  std::int64_t utc_unix_ns = 0;  ///< 0 while UTC is unknown
};

}  // namespace navd
