// SPDX-License-Identifier: Apache-2.0
#include "daemon/log/journal_stream.hpp"

#include <sys/stat.h>

#include <charconv>
#include <cstdlib>

namespace navd::log {
namespace {

bool parse_u64(std::string_view text, std::uint64_t& out) noexcept {
  if (text.empty()) return false;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc{} && end == text.data() + text.size();
}

}  // namespace

bool journal_stream_matches(std::string_view value, std::uint64_t device, std::uint64_t inode) noexcept {
  const auto colon = value.find(':');
  if (colon == std::string_view::npos) return false;
  std::uint64_t dev = 0;
  std::uint64_t ino = 0;
  if (!parse_u64(value.substr(0, colon), dev) || !parse_u64(value.substr(colon + 1), ino)) return false;
  return dev == device && ino == inode;
}

bool stderr_is_journal() noexcept {
  const char* value = std::getenv("JOURNAL_STREAM");
  if (!value) return false;
  struct stat st {};
  if (fstat(2, &st) != 0) return false;
  return journal_stream_matches(value, static_cast<std::uint64_t>(st.st_dev), static_cast<std::uint64_t>(st.st_ino));
}

}  // namespace navd::log
