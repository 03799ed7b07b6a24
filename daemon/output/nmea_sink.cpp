// SPDX-License-Identifier: Apache-2.0
#include "daemon/output/nmea_sink.hpp"

namespace navd {

std::size_t count_sentences(std::string_view text) noexcept {
  std::size_t n = 0;
  for (std::size_t i = 0; i + 1 < text.size(); ++i)
    if (text[i] == '\r' && text[i + 1] == '\n') ++n;
  return n;
}

}  // namespace navd
