// SPDX-License-Identifier: Apache-2.0
#include "drivers/transport/rate_limited_log.hpp"

namespace drivers {

void RateLimitedLog::operator()(std::string_view msg) {
  if (!log_) return;
  const MonoTimeNs now = clock_ ? clock_() : mono_now_ns();
  if (have_last_ && msg == last_ && now - last_t_ < interval_ns_) {
    ++suppressed_;
    ++suppressed_total_;
    return;
  }
  if (suppressed_ && msg == last_) {
    log_(std::string(msg) + " (repeated " + std::to_string(suppressed_) + " more times)");
  } else {
    log_(msg);
  }
  suppressed_ = 0;
  last_.assign(msg);
  last_t_ = now;
  have_last_ = true;
}

}  // namespace drivers
