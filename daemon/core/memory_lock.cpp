// SPDX-License-Identifier: Apache-2.0
#include "daemon/core/memory_lock.hpp"
#include "drivers/common/errno_text.hpp"

#include <sys/mman.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace navd {

std::string lock_memory() {
  if (::mlockall(MCL_CURRENT | MCL_FUTURE) == 0) return {};
  return std::string("mlockall not permitted (") + drivers::errno_text(errno) +
         "): memory may be paged out under pressure";
}

std::optional<std::uint64_t> locked_memory_bytes() {
  // proc(5): "VmLck: <n> kB".
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (!line.starts_with("VmLck:")) continue;
    std::istringstream fields(line.substr(6));
    std::uint64_t kib = 0;
    std::string unit;
    if (!(fields >> kib >> unit) || unit != "kB") return std::nullopt;
    return kib * 1024;
  }
  return std::nullopt;
}

}  // namespace navd
