// SPDX-License-Identifier: Apache-2.0
// Splits a byte stream into '\n'-terminated lines with a bound on the line length, so one
// client cannot make navd buffer without limit (docs/protocol.md, "Limits").
#pragma once
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace navd {

class LineBuffer {
 public:
  explicit LineBuffer(std::size_t max_line_bytes) : max_line_bytes_(max_line_bytes) {}

  void append(std::string_view bytes) { buffer_.append(bytes); }
  /// The next complete line without '\n' (and without a trailing '\r').
  std::optional<std::string> next_line();
  /// A line longer than the limit has started (complete or not): the stream is unusable.
  bool oversize() const;
  std::size_t max_line_bytes() const { return max_line_bytes_; }

 private:
  std::size_t max_line_bytes_;
  std::string buffer_;
  std::size_t scanned_ = 0;  ///< bytes of buffer_ known to hold no '\n'
};

}  // namespace navd
