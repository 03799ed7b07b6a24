// SPDX-License-Identifier: Apache-2.0
#include "daemon/record/recorder.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "daemon/record/log_naming.hpp"
#include "drivers/common/errno_text.hpp"

namespace navd::record {
namespace {

std::int64_t monotonic_now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return std::int64_t{ts.tv_sec} * 1'000'000'000 + ts.tv_nsec;
}

}  // namespace

Recorder::Recorder(RecordingOptions options, UtcClock utc_now, RecorderFileOps file_ops)
    : options_(std::move(options)), utc_now_(std::move(utc_now)), file_ops_(std::move(file_ops)) {
  // A file must hold at least its header and a record; the total bound wins over the file size.
  options_.max_file_bytes = std::max<std::uint64_t>(1, std::min(options_.max_file_bytes, options_.max_total_bytes));
  buffer_.reserve(kFlushThresholdBytes + encoded_record_bytes(kMaxPayloadBytes));
}

Recorder::~Recorder() { close(); }

long Recorder::sys_write(const void* data, std::size_t size) {
  return file_ops_.write ? file_ops_.write(fd_, data, size) : ::write(fd_, data, size);
}

int Recorder::sys_fsync() { return file_ops_.fsync ? file_ops_.fsync(fd_) : ::fsync(fd_); }

bool Recorder::open(const std::string& directory, LogHeader header) {
  close();
  stats_ = RecorderStats{};
  stats_.directory = directory;
  header_ = std::move(header);
  sequence_ = 0;
  prologue_.clear();
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (ec) {
    fail("cannot create " + directory, ec.value());
    return false;
  }
  if (!open_file()) return false;
  session_ = true;
  return true;
}

void Recorder::fail(const std::string& what, int err) {
  ++stats_.write_errors;
  stats_.last_error = what + ": " + drivers::errno_text(err);
  stats_.active = false;
}

bool Recorder::open_file() {
  const std::int64_t utc_ns = utc_now_ ? utc_now_() : 0;
  const std::int64_t mono_ns = monotonic_now_ns();
  header_.created_utc_ns = utc_ns > 0 ? utc_ns : 0;
  std::string path;
  int fd = -1;
  // O_EXCL: a restart within the same second must not overwrite the previous run's file.
  for (int attempt = 0; attempt < 1000 && fd < 0; ++attempt) {
    path = (std::filesystem::path(stats_.directory) / log_file_name(utc_ns, mono_ns, sequence_++)).string();
    fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0640);
    if (fd < 0 && errno != EEXIST) break;
  }
  if (fd < 0) {
    const int err = errno;
    fail("cannot create " + path, err);
    return false;
  }
  fd_ = fd;
  stats_.file = path;
  stats_.active = true;
  ++stats_.files_opened;
  buffer_.clear();
  buffered_records_ = 0;
  records_in_file_ = 0;
  append_header(buffer_, header_);
  stats_.file_bytes = buffer_.size();
  stats_.bytes += buffer_.size();
  enforce_total_bound();
  return true;
}

void Recorder::close_file(bool sync) {
  if (fd_ < 0) return;
  flush();
  if (fd_ >= 0) {
    if (sync && sys_fsync() != 0) {
      const int err = errno;
      fail("fsync " + stats_.file, err);
    }
    ::close(fd_);
    fd_ = -1;
  }
  stats_.active = false;
}

void Recorder::close() {
  close_file(true);
  session_ = false;
  stats_.file.clear();
  stats_.file_bytes = 0;
}

bool Recorder::flush() {
  if (fd_ < 0) return false;
  std::size_t done = 0;
  while (done < buffer_.size()) {
    const long n = sys_write(buffer_.data() + done, buffer_.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : ENOSPC;
      records_in_file_ -= buffered_records_;
      stats_.dropped_records += buffered_records_;
      stats_.records -= buffered_records_;
      fail("write " + stats_.file, err);
      ::close(fd_);
      fd_ = -1;
      buffer_.clear();
      buffered_records_ = 0;
      retry_at_ns_ = last_t_ns_ + kRetryInterval_ns;
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  buffer_.clear();
  buffered_records_ = 0;
  // Writes into a file whose name was removed succeed and vanish: notice it.
  struct stat st{};
  if (::fstat(fd_, &st) == 0 && st.st_nlink == 0) {
    stats_.dropped_records += records_in_file_;
    stats_.records -= records_in_file_;
    fail("recording " + stats_.file + " was deleted", ENOENT);
    ::close(fd_);
    fd_ = -1;
    retry_at_ns_ = last_t_ns_ + kRetryInterval_ns;
    return false;
  }
  return true;
}

void Recorder::append(RecordType type, std::uint16_t source, std::int64_t t_mono_ns,
                      std::span<const std::uint8_t> payload) {
  if (!session_) return;
  last_t_ns_ = t_mono_ns;
  if (fd_ < 0) {
    if (t_mono_ns < retry_at_ns_) {
      ++stats_.dropped_records;
      return;
    }
    retry_at_ns_ = t_mono_ns + kRetryInterval_ns;  // the next attempt, should this one fail
    if (!open_file()) {
      ++stats_.dropped_records;
      return;
    }
    write_prologue(t_mono_ns);
  }
  const std::uint64_t size = encoded_record_bytes(payload.size());
  if (records_in_file_ > 0 && stats_.file_bytes + size > options_.max_file_bytes) {
    close_file(false);
    if (!open_file()) {
      retry_at_ns_ = t_mono_ns + kRetryInterval_ns;
      ++stats_.dropped_records;
      return;
    }
    write_prologue(t_mono_ns);
  }
  append_record(buffer_, type, source, t_mono_ns, payload);
  ++buffered_records_;
  ++records_in_file_;
  ++stats_.records;
  stats_.file_bytes += size;
  stats_.bytes += size;
  if (buffer_.size() >= kFlushThresholdBytes) flush();
}

void Recorder::write_prologue(std::int64_t t_mono_ns) {
  for (const std::string& text : prologue_) {
    const std::string_view t = std::string_view(text).substr(0, kMaxPayloadBytes);
    append_record(buffer_, RecordType::marker, prologue_source_, t_mono_ns,
                  std::span(reinterpret_cast<const std::uint8_t*>(t.data()), t.size()));
    const std::uint64_t size = encoded_record_bytes(t.size());
    ++buffered_records_;
    ++records_in_file_;
    ++stats_.records;
    stats_.file_bytes += size;
    stats_.bytes += size;
  }
}

void Recorder::write_chunk(std::uint16_t source, std::int64_t t_mono_ns, std::span<const std::uint8_t> bytes) {
  // A chunk above the format's record limit is split; the pieces share the receive stamp.
  do {
    const std::size_t n = std::min<std::size_t>(bytes.size(), kMaxPayloadBytes);
    append(RecordType::raw_chunk, source, t_mono_ns, bytes.first(n));
    bytes = bytes.subspan(n);
  } while (!bytes.empty());
}

void Recorder::write_pps(std::uint16_t source, std::int64_t t_mono_ns, const PpsPayload& edge) {
  const auto payload = encode_pps(edge);
  append(RecordType::pps_edge, source, t_mono_ns, payload);
}

void Recorder::write_marker(std::uint16_t source, std::int64_t t_mono_ns, std::string_view text) {
  text = text.substr(0, kMaxPayloadBytes);
  append(RecordType::marker, source, t_mono_ns,
         std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

void Recorder::enforce_total_bound() {
  namespace fs = std::filesystem;
  struct Old {
    fs::path path;
    std::uint64_t bytes;
    fs::file_time_type mtime;
  };
  std::vector<Old> old;
  std::uint64_t total = 0;
  std::error_code ec;
  for (fs::directory_iterator it(stats_.directory, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (!is_log_file_name(name) || it->path() == fs::path(stats_.file)) continue;
    std::error_code e2;
    if (!it->is_regular_file(e2)) continue;
    const auto bytes = it->file_size(e2);
    const auto mtime = it->last_write_time(e2);
    if (e2) continue;
    old.push_back({it->path(), bytes, mtime});
    total += bytes;
  }
  // Room for the file just opened to grow to its limit.
  const std::uint64_t budget =
      options_.max_total_bytes > options_.max_file_bytes ? options_.max_total_bytes - options_.max_file_bytes : 0;
  if (total <= budget) return;
  // Oldest first: by modification time (names of monotonic-stamped files do not order across
  // boots), then by name.
  std::sort(old.begin(), old.end(), [](const Old& a, const Old& b) {
    return a.mtime != b.mtime ? a.mtime < b.mtime : a.path < b.path;
  });
  for (const Old& o : old) {
    if (total <= budget) break;
    std::error_code e3;
    if (fs::remove(o.path, e3)) {
      total -= o.bytes;
      ++stats_.files_deleted;
    } else if (e3) {
      stats_.last_error = "cannot delete " + o.path.string() + ": " + e3.message();
    }
  }
}

}  // namespace navd::record
