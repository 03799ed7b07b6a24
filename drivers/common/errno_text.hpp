// SPDX-License-Identifier: Apache-2.0
// The text of an errno value for a message, defined once for the whole project. Through
// std::generic_category (thread-safe, unlike std::strerror's shared buffer): navd's threads
// report failures concurrently.
#pragma once

#include <string>
#include <string_view>
#include <system_error>

namespace drivers {

/// "No such file or directory" for ENOENT.
inline std::string errno_text(int err) { return std::error_code(err, std::generic_category()).message(); }

/// "cannot open /dev/pps0: No such file or directory".
inline std::string errno_text(std::string_view what, int err) {
  std::string s(what);
  s += ": ";
  s += errno_text(err);
  return s;
}

}  // namespace drivers
