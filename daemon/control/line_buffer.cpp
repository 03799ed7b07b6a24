// SPDX-License-Identifier: Apache-2.0
#include "daemon/control/line_buffer.hpp"

namespace navd {

std::optional<std::string> LineBuffer::next_line() {
  const std::size_t nl = buffer_.find('\n', scanned_);
  if (nl == std::string::npos) {
    scanned_ = buffer_.size();
    return std::nullopt;
  }
  if (nl > max_line_bytes_) {
    scanned_ = nl;
    return std::nullopt;
  }
  std::string line = buffer_.substr(0, nl);
  buffer_.erase(0, nl + 1);
  scanned_ = 0;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return line;
}

bool LineBuffer::oversize() const {
  const std::size_t nl = buffer_.find('\n');
  return (nl == std::string::npos ? buffer_.size() : nl) > max_line_bytes_;
}

}  // namespace navd
