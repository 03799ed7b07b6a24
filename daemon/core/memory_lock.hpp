// SPDX-License-Identifier: Apache-2.0
// Locking navd's memory in RAM ([realtime] lock_memory): a page fault on the navigation path
// would cost a disk read. Without the privilege (CAP_IPC_LOCK or a large enough
// RLIMIT_MEMLOCK) navd runs on, unlocked, and says so.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

namespace navd {

/// mlockall(MCL_CURRENT | MCL_FUTURE). Empty when done, else the warning to log.
std::string lock_memory();

/// VmLck of this process (/proc/self/status), in bytes; nothing when it cannot be read.
std::optional<std::uint64_t> locked_memory_bytes();

}  // namespace navd
