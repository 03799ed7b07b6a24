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

namespace navd::record {
namespace {

/// A calibration file is a few KiB per history entry; anything far larger is not ours.
constexpr std::uintmax_t kMaxFileBytes = 16u << 20;
constexpr std::string_view kTempInfix = ".tmp-";

std::string errno_text(const std::string& what, int err) { return what + ": " + std::strerror(err); }

bool write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = ENOSPC;
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  return true;
}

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

/// The whole file, or why not: a read error is reported, never taken for an empty file.
std::optional<std::string> read_whole(const std::string& path, std::string* error) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    *error = errno_text(path + ": cannot open", errno);
    return std::nullopt;
  }
  std::string text;
  char buf[16384];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      *error = errno_text(path + ": cannot read", errno);
      ::close(fd);
      return std::nullopt;
    }
    if (n == 0) break;
    text.append(buf, static_cast<std::size_t>(n));
    if (text.size() > kMaxFileBytes) {
      *error = path + ": too large (grew while being read)";
      ::close(fd);
      return std::nullopt;
    }
  }
  ::close(fd);
  return text;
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
  const std::optional<std::string> text = read_whole(path, &result.message);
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

  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    result.message = errno_text("cannot create " + temp.string(), errno);
    return result;
  }
  // The data must be on disk before the rename makes it the calibration, or a power cut could
  // leave the new name pointing at an empty file.
  if (!write_all(fd, text) || ::fsync(fd) != 0) {
    result.message = errno_text("cannot write " + temp.string(), errno);
    ::close(fd);
    ::unlink(temp.c_str());
    return result;
  }
  if (::close(fd) != 0) {
    result.message = errno_text("cannot write " + temp.string(), errno);
    ::unlink(temp.c_str());
    return result;
  }
  if (::rename(temp.c_str(), target.c_str()) != 0) {
    result.message = errno_text("cannot rename " + temp.string() + " to " + path, errno);
    ::unlink(temp.c_str());
    return result;
  }
  // The rename itself is durable only once the directory is synced.
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd < 0 || ::fsync(dfd) != 0) {
    result.message = errno_text("saved " + path + " but cannot sync " + dir.string(), errno);
    if (dfd >= 0) ::close(dfd);
    return result;
  }
  ::close(dfd);
  result.ok = true;
  return result;
}

}  // namespace navd::record
