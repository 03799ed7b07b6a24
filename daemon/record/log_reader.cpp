// SPDX-License-Identifier: Apache-2.0
#include "daemon/record/log_reader.hpp"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "daemon/record/log_naming.hpp"

namespace navd::record {

const char* to_string(DamageKind k) {
  switch (k) {
    case DamageKind::unreadable_file: return "unreadable file";
    case DamageKind::bad_header: return "bad header";
    case DamageKind::truncated_record: return "truncated record";
    case DamageKind::bad_length: return "bad record length";
    case DamageKind::bad_crc: return "bad CRC";
  }
  return "unknown";
}

std::string describe(const LogDamage& d) {
  return d.file + ": byte " + std::to_string(d.offset) + ": " + d.reason;
}

LogReader::LogReader(std::vector<std::string> files, LogReaderOptions options)
    : files_(std::move(files)), options_(options) {
  namespace fs = std::filesystem;
  std::stable_sort(files_.begin(), files_.end(), [](const std::string& a, const std::string& b) {
    const std::string fa = fs::path(a).filename().string(), fb = fs::path(b).filename().string();
    return fa != fb ? fa < fb : a < b;
  });
}

void LogReader::report(DamageKind kind, std::uint64_t offset, std::string reason) {
  damage_.push_back(LogDamage{files_[index_], offset, kind, std::move(reason)});
  if (options_.stop_at_damage) stopped_ = true;
}

bool LogReader::open_next_file() {
  if (started_) ++index_;
  started_ = true;
  in_.close();
  in_.clear();
  while (index_ < files_.size() && !stopped_) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(files_[index_], ec);
    in_.open(files_[index_], std::ios::binary);
    if (ec || !in_) {
      in_.close();
      in_.clear();
      report(DamageKind::unreadable_file, 0, "cannot open: " + (ec ? ec.message() : std::string("open failed")));
      ++index_;
      continue;
    }
    size_ = size;
    offset_ = 0;
    if (read_header()) return true;
    header_.reset();
    in_.close();
    in_.clear();
    ++index_;
  }
  return false;
}

bool LogReader::read_header() {
  std::array<std::uint8_t, kHeaderPreambleBytes> pre{};
  if (bytes_left() < pre.size()) {
    report(DamageKind::bad_header, 0, "file too short for a navd log header");
    return false;
  }
  in_.read(reinterpret_cast<char*>(pre.data()), pre.size());
  std::string error;
  const auto preamble = decode_preamble(std::span<const std::uint8_t, kHeaderPreambleBytes>(pre), error);
  if (!in_ || !preamble) {
    report(DamageKind::bad_header, 0, in_ ? error : "read error");
    return false;
  }
  const std::uint64_t total = kHeaderPreambleBytes + std::uint64_t{preamble->body_length} + 4;
  if (size_ < total) {
    report(DamageKind::bad_header, 0, "header truncated");
    return false;
  }
  buffer_.assign(pre.begin(), pre.end());
  buffer_.resize(total);
  in_.read(reinterpret_cast<char*>(buffer_.data() + pre.size()), static_cast<std::streamsize>(total - pre.size()));
  auto header = in_ ? decode_header(buffer_, error) : std::nullopt;
  if (!header) {
    report(DamageKind::bad_header, 0, in_ ? error : "read error");
    return false;
  }
  header_ = std::move(header);
  offset_ = total;
  return true;
}

std::optional<LogEntry> LogReader::next() {
  if (!started_ && !open_next_file()) return std::nullopt;
  while (!stopped_ && index_ < files_.size()) {
    if (bytes_left() == 0) {
      if (!open_next_file()) return std::nullopt;
      continue;
    }
    const std::uint64_t at = offset_;
    std::array<std::uint8_t, kRecordHeaderBytes> pre{};
    if (bytes_left() < pre.size()) {
      report(DamageKind::truncated_record, at,
             "truncated record (" + std::to_string(bytes_left()) + " bytes of a record header)");
      if (!open_next_file()) return std::nullopt;
      continue;
    }
    in_.read(reinterpret_cast<char*>(pre.data()), pre.size());
    const RecordPreamble p = decode_record_preamble(std::span<const std::uint8_t, kRecordHeaderBytes>(pre));
    // The length is checked before the CRC can be: a garbage length must not make us read (or
    // allocate) gigabytes.
    if (!in_ || p.payload_length > kMaxPayloadBytes) {
      report(DamageKind::bad_length, at,
             in_ ? "record length " + std::to_string(p.payload_length) + " is implausible" : "read error");
      if (!open_next_file()) return std::nullopt;
      continue;
    }
    const std::uint64_t rest = std::uint64_t{p.payload_length} + kRecordCrcBytes;
    if (bytes_left() - pre.size() < rest) {
      report(DamageKind::truncated_record, at,
             "truncated record (needs " + std::to_string(pre.size() + rest) + " bytes, " +
                 std::to_string(bytes_left()) + " left)");
      if (!open_next_file()) return std::nullopt;
      continue;
    }
    buffer_.assign(pre.begin(), pre.end());
    buffer_.resize(pre.size() + rest);
    in_.read(reinterpret_cast<char*>(buffer_.data() + pre.size()), static_cast<std::streamsize>(rest));
    const std::size_t crc_at = buffer_.size() - kRecordCrcBytes;
    std::uint32_t stored = 0;
    for (int i = 3; i >= 0; --i) stored = (stored << 8) | buffer_[crc_at + static_cast<std::size_t>(i)];
    if (!in_ || crc32(std::span(buffer_).first(crc_at)) != stored) {
      report(DamageKind::bad_crc, at, in_ ? "record CRC mismatch" : "read error");
      if (!open_next_file()) return std::nullopt;
      continue;
    }
    offset_ += buffer_.size();
    if (!is_known(p.type)) {
      ++skipped_unknown_;
      continue;
    }
    LogEntry e;
    e.record.type = static_cast<RecordType>(p.type);
    e.record.source = p.source;
    e.record.t_mono_ns = p.t_mono_ns;
    e.record.payload.assign(buffer_.begin() + static_cast<std::ptrdiff_t>(kRecordHeaderBytes),
                            buffer_.begin() + static_cast<std::ptrdiff_t>(crc_at));
    e.file_index = index_;
    e.offset = at;
    ++records_;
    return e;
  }
  return std::nullopt;
}

std::vector<std::string> list_log_files(const std::string& directory) {
  std::vector<std::string> out;
  std::error_code ec;
  for (std::filesystem::directory_iterator it(directory, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (is_log_file_name(name)) out.push_back(it->path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace navd::record
