// SPDX-License-Identifier: Apache-2.0
// The stored DVL calibration and its history: <state_directory>/calibration.toml, human
// readable (degrees in the file, radians inside). Saved atomically (temp file in the same
// directory, fsync, rename over the old file, fsync of the directory), so a kill -9 or a power
// cut at any instant leaves the old or the new file, never a broken one. A missing, corrupt,
// partial or out-of-range file loads as nothing with a message naming why: the caller then
// starts with the zero calibration and the uncalibrated prior sigma, and says so loudly.
//
// File layout:
//   format = "navd.calibration.v1"
//   [current]                      the calibration in use
//   misalignment_deg = [a, b, g]   sigma_misalignment_deg = [...]
//   scale_factor = k               sigma_scale_factor = s
//   accepted_utc = 2024-05-01T12:00:00.000Z      (absent when UTC was unknown)
//   accepted_parameters = [true, true, true, true]   alpha, beta, gamma, k taken
//   source = "accept"              accept | set (set by command, no data window)
//   navd_version = "0.1.0"
//   [current.window]   start_utc/end_utc (datetimes) or start_monotonic_s/end_monotonic_s
//   [current.manoeuvre] distance_m, duration_s, loops, port_turned_deg, starboard_turned_deg,
//                       straight_legs
//   [[history]]        the same fields for each calibration, oldest first, current last
//   [end] history_entries = N      last: a file cut short is detected by its absence
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "nav/calibration_manager.hpp"
#include "nav/config.hpp"

namespace navd::record {

inline constexpr std::string_view kCalibrationFileName = "calibration.toml";
inline constexpr std::string_view kCalibrationFormat = "navd.calibration.v1";
inline constexpr std::size_t kDefaultMaxHistory = 100;

/// The data a calibration was estimated from: UTC when it was known, else monotonic seconds.
struct DataWindow {
  bool utc = false;
  std::int64_t start_ns = 0;  ///< UTC ns since 1970 (utc) or monotonic ns
  std::int64_t end_ns = 0;
  bool operator==(const DataWindow&) const = default;
};

struct ManoeuvreSummary {
  double distance_m = 0.0;
  double duration_s = 0.0;       ///< time collecting
  double loops = 0.0;
  double port_turned_rad = 0.0;
  double starboard_turned_rad = 0.0;
  int straight_legs = 0;
  bool operator==(const ManoeuvreSummary&) const = default;
};

struct CalibrationEntry {
  nav::DvlCalibration calibration;
  std::optional<std::int64_t> accepted_utc_ns;   ///< absent: UTC unknown when accepted
  std::array<bool, 4> accepted_parameters{true, true, true, true};  ///< alpha, beta, gamma, k
  std::string source = "accept";                 ///< accept | set
  std::optional<DataWindow> window;
  std::optional<ManoeuvreSummary> manoeuvre;
  std::string navd_version;
};

struct StoredCalibration {
  CalibrationEntry current;
  std::vector<CalibrationEntry> history;  ///< oldest first
};

struct LoadResult {
  std::optional<StoredCalibration> stored;
  std::string message;  ///< why nothing was loaded, or what was
};

struct SaveResult {
  bool ok = false;
  std::string message;  ///< the error when !ok
};

/// Plausibility bounds for a loaded calibration (a file outside them is rejected, not clamped).
struct StoreLimits {
  double max_abs_misalignment_rad = 45.0 * nav::kDegToRad;
  double max_abs_scale_factor = 0.5;
  double max_sigma_misalignment_rad = 45.0 * nav::kDegToRad;
  double max_sigma_scale_factor = 1.0;
};

/// What an accept needs besides the core's AcceptResult.
struct AcceptContext {
  std::optional<std::int64_t> accepted_utc_ns;
  /// UTC - monotonic (ns) when the clock model knows it: the data window is then stored in UTC.
  std::optional<std::int64_t> utc_minus_monotonic_ns;
  std::string navd_version;
};

/// The entry for an accepted calibration (AcceptResult::new_calibration, its window and manoeuvre).
CalibrationEntry entry_from_accept(const nav::AcceptResult& result, const AcceptContext& context);
/// Makes `entry` current and appends it to the history, keeping the last `max_history`.
void push_current(StoredCalibration& stored, CalibrationEntry entry, std::size_t max_history = kDefaultMaxHistory);

LoadResult load_calibration(const std::string& path, const StoreLimits& limits = {});
/// Writes atomically; the history is trimmed to `max_history`. Leftover temp files of earlier
/// saves in the directory are removed. Never throws.
SaveResult save_calibration(const std::string& path, const StoredCalibration& stored,
                            std::size_t max_history = kDefaultMaxHistory);

/// The store as an object: the limits and the history bound set once (from the configuration).
class CalibrationStore {
 public:
  explicit CalibrationStore(StoreLimits limits = {}, std::size_t max_history = kDefaultMaxHistory)
      : limits_(limits), max_history_(max_history) {}
  /// <state_directory>/calibration.toml.
  static std::string path_in(const std::string& state_directory);
  LoadResult load(const std::string& path) const { return load_calibration(path, limits_); }
  SaveResult save(const std::string& path, const StoredCalibration& stored) const {
    return save_calibration(path, stored, max_history_);
  }
  std::size_t max_history() const { return max_history_; }

 private:
  StoreLimits limits_;
  std::size_t max_history_;
};

}  // namespace navd::record
