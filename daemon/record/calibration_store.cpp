// SPDX-License-Identifier: Apache-2.0
#include "daemon/record/calibration_store.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string>
#include <system_error>

#include "daemon/record/calibration_toml.hpp"
#include "daemon/record/durable_file.hpp"

namespace navd::record {
namespace {

/// A calibration file is a few KiB per history entry; anything far larger is not ours.
constexpr std::uintmax_t kMaxFileBytes = 16u << 20;
constexpr std::string_view kTempInfix = ".tmp-";

/// The pid in a temp file name of ours ("<target>.tmp-<pid>"), if it is one.
std::optional<pid_t> temp_pid(const std::string& name, const std::string& prefix) {
  if (!name.starts_with(prefix) || name.size() == prefix.size() || name.size() - prefix.size() > 9) return std::nullopt;
  pid_t pid = 0;
  for (std::size_t i = prefix.size(); i < name.size(); ++i) {
    if (name[i] < '0' || name[i] > '9') return std::nullopt;
    pid = pid * 10 + (name[i] - '0');
  }
  return pid > 0 ? std::optional<pid_t>(pid) : std::nullopt;
}

/// Temp files of earlier saves that a kill left behind: only names this store makes
/// (<target>.tmp-<pid>) and only of a process that is gone, so a user's file that happens to
/// share the prefix and a save in progress elsewhere are left alone.
void remove_stale_temps(const std::filesystem::path& target, const std::filesystem::path& keep) {
  const std::string prefix = target.filename().string() + std::string(kTempInfix);
  std::error_code ec;
  const auto dir = target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const auto& p = it->path();
    if (p == keep) continue;
    const std::optional<pid_t> pid = temp_pid(p.filename().string(), prefix);
    if (!pid || (*pid != ::getpid() && !(::kill(*pid, 0) != 0 && errno == ESRCH))) continue;
    std::error_code e2;
    if (std::filesystem::is_regular_file(it->symlink_status(e2))) std::filesystem::remove(p, e2);
  }
}

}  // namespace

std::string CalibrationStore::path_in(const std::string& state_directory) {
  return (std::filesystem::path(state_directory) / kCalibrationFileName).string();
}

CalibrationEntry entry_from_accept(const nav::AcceptResult& result, const AcceptContext& context) {
  CalibrationEntry e;
  e.calibration = result.new_calibration;
  e.accepted_utc_ns = context.accepted_utc_ns;
  e.accepted_parameters = result.accepted;
  e.source = "accept";
  e.navd_version = context.navd_version;
  DataWindow w;
  w.utc = context.utc_minus_monotonic_ns.has_value();
  const std::int64_t shift = context.utc_minus_monotonic_ns.value_or(0);
  w.start_ns = result.data_start.ns + shift;
  w.end_ns = result.data_end.ns + shift;
  e.window = w;
  const nav::ManoeuvreProgress& m = result.manoeuvre;
  e.manoeuvre = ManoeuvreSummary{m.distance_m,      m.collecting_s,          m.loops,
                                 m.port_turned_rad, m.starboard_turned_rad, m.straight_legs};
  return e;
}

void push_current(StoredCalibration& stored, CalibrationEntry entry, std::size_t max_history) {
  stored.history.push_back(entry);
  stored.current = std::move(entry);
  if (stored.history.size() > max_history)
    stored.history.erase(stored.history.begin(),
                         stored.history.begin() + static_cast<std::ptrdiff_t>(stored.history.size() - max_history));
}

LoadResult load_calibration(const std::string& path, const StoreLimits& limits) {
  LoadResult result;
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) {
    result.message = "no stored calibration (" + path + " does not exist): starting uncalibrated";
    return result;
  }
  if (!std::filesystem::is_regular_file(status)) {
    result.message = path + ": not a regular file";
    return result;
  }
  const auto size = std::filesystem::file_size(path, ec);
  if (ec || size > kMaxFileBytes) {
    result.message = path + (ec ? ": " + ec.message() : ": too large (" + std::to_string(size) + " bytes)");
    return result;
  }
  const std::optional<std::string> text = read_small_file(path, kMaxFileBytes, &result.message);
  if (!text) return result;
  return from_toml(*text, path, limits);
}

SaveResult save_calibration(const std::string& path, const StoredCalibration& stored, std::size_t max_history) {
  namespace fs = std::filesystem;
  SaveResult result;
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) {
    result.message = "cannot create " + dir.string() + ": " + ec.message();
    return result;
  }
  const std::string text = to_toml(stored, max_history);
  const fs::path temp = target.string() + std::string(kTempInfix) + std::to_string(::getpid());
  remove_stale_temps(target, temp);

  result.message = write_durably(path, temp.string(), text);
  if (!result.message.empty()) return result;
  result.ok = true;
  return result;
}

}  // namespace navd::record
