// SPDX-License-Identifier: Apache-2.0
// Small state files written so that a kill or a power cut leaves the old file or the new one,
// never a mix or an empty one (the stored calibration, the calibration checkpoint), and read
// so that a read error is reported, never taken for an empty file.
#pragma once
#include <cstddef>
#include <optional>
#include <string>

namespace navd::record {

/// Writes `text` to `temp`, fsyncs it, renames it over `path` and fsyncs the directory: on disk
/// before the rename makes it the file (or a power cut could leave the name on an empty file),
/// and the rename itself durable. Empty on success, else what failed (with the system's reason);
/// on failure the temp file is removed and `path` is as it was.
std::string write_durably(const std::string& path, const std::string& temp, const std::string& text);

/// The whole file, or nullopt with *error set: cannot open, cannot read (an I/O error), or more
/// than max_bytes (not a file of ours).
std::optional<std::string> read_small_file(const std::string& path, std::size_t max_bytes, std::string* error);

}  // namespace navd::record
