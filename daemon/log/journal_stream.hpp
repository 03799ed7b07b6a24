// SPDX-License-Identifier: Apache-2.0
// Is stderr connected to the journal? systemd sets JOURNAL_STREAM="<device>:<inode>" for a
// service whose stderr is a journal stream (systemd.exec(5), "Environment variables set");
// the variable is inherited, so it counts only if it matches stderr's own st_dev:st_ino.
#pragma once
#include <cstdint>
#include <string_view>

namespace navd::log {

/// True if value ("DEV:INO", decimal) names the file with the given device and inode.
bool journal_stream_matches(std::string_view value, std::uint64_t device, std::uint64_t inode) noexcept;
/// True if JOURNAL_STREAM names stderr (fd 2).
bool stderr_is_journal() noexcept;

}  // namespace navd::log
