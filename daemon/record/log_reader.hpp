// SPDX-License-Identifier: Apache-2.0
// Reads navd logs (.navlog, see log_format.hpp) record by record, across the files of a
// rotated recording in name order. Damage (a truncated record, a bad CRC, a bad header, an
// implausible length) ends the reading of that file: everything before it is yielded, the place
// is reported (file, byte offset, reason), and reading continues with the next file unless
// stop_at_damage is set. Never throws on file content.
#pragma once
#include <cstdint>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "daemon/record/log_format.hpp"

namespace navd::record {

enum class DamageKind : std::uint8_t { unreadable_file, bad_header, truncated_record, bad_length, bad_crc };
const char* to_string(DamageKind k);

struct LogDamage {
  std::string file;
  std::uint64_t offset = 0;  ///< byte offset of the damaged header or record in that file
  DamageKind kind = DamageKind::bad_crc;
  std::string reason;        ///< for people: "truncated record (needs 40 bytes, 12 left)"
};
/// "FILE: byte OFFSET: REASON".
std::string describe(const LogDamage& d);

struct LogReaderOptions {
  bool stop_at_damage = false;  ///< false: skip to the next file after damage
};

/// A record and where it came from.
struct LogEntry {
  LogRecord record;
  std::size_t file_index = 0;  ///< into files()
  std::uint64_t offset = 0;    ///< byte offset of the record in its file
};

class LogReader {
 public:
  /// Files are read sorted by file name (navd's names sort chronologically).
  explicit LogReader(std::vector<std::string> files, LogReaderOptions options = {});

  /// The next record, or nothing at the end of the last file (or at damage with stop_at_damage).
  std::optional<LogEntry> next();

  const std::vector<std::string>& files() const { return files_; }
  /// Header of the file being read, or of the last one read at the end (nothing before the
  /// first next() or when no header was good).
  const LogHeader* header() const { return header_ ? &*header_ : nullptr; }
  std::size_t file_index() const { return index_; }
  const std::vector<LogDamage>& damage() const { return damage_; }
  /// Records skipped because their type is unknown to this version (CRC good, so not damage).
  std::uint64_t skipped_unknown() const { return skipped_unknown_; }
  std::uint64_t records_read() const { return records_; }

 private:
  bool open_next_file();
  bool read_header();
  void report(DamageKind kind, std::uint64_t offset, std::string reason);
  std::uint64_t bytes_left() const { return size_ - offset_; }

  std::vector<std::string> files_;
  LogReaderOptions options_;
  std::size_t index_ = 0;
  bool started_ = false, stopped_ = false;
  std::ifstream in_;
  std::uint64_t size_ = 0, offset_ = 0;
  std::optional<LogHeader> header_;
  std::vector<LogDamage> damage_;
  std::vector<std::uint8_t> buffer_;
  std::uint64_t skipped_unknown_ = 0, records_ = 0;
};

/// navd's log files (navd-*.navlog) in a directory, sorted by name; empty on error.
std::vector<std::string> list_log_files(const std::string& directory);

}  // namespace navd::record
