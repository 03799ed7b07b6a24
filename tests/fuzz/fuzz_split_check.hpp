// SPDX-License-Identifier: Apache-2.0
// Shared helper of the text-protocol fuzz targets: runs a parser over the
// input twice -- in one chunk, and in chunks whose sizes come from the input
// itself -- and aborts if the decoded line sequences differ (chunk boundaries
// must never change what is decoded) or a step consumes nothing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>
#include <string>
#include <vector>

namespace fuzz {

template <class Parser, class OnMessage>
std::vector<std::string> run_chunks(Parser& p, const std::uint8_t* data, std::size_t size, bool split,
                                    OnMessage&& on_message) {
  std::vector<std::string> lines;
  std::size_t at = 0, k = 0;
  while (at < size) {
    std::size_t n = size - at;
    if (split) n = std::min<std::size_t>(n, 1 + (data[k++ % size] % 17));
    std::span<const std::uint8_t> in(data + at, n);
    while (!in.empty()) {
      const auto r = p.step(in, static_cast<std::int64_t>(at));
      if (r.consumed == 0 || r.consumed > in.size()) std::abort();
      in = in.subspan(r.consumed);
      if (r.status == drivers::FrameStatus::good) {
        lines.emplace_back(on_message(p));
      }
    }
    at += n;
  }
  p.finish();
  return lines;
}

template <class Parser, class OnMessage>
void check_split_invariance(const std::uint8_t* data, std::size_t size, OnMessage&& on_message) {
  Parser whole;
  Parser pieces;
  const auto a = run_chunks(whole, data, size, false, on_message);
  const auto b = run_chunks(pieces, data, size, true, on_message);
  if (a != b) std::abort();
  if (whole.counters().good() != pieces.counters().good()) std::abort();
}

}  // namespace fuzz
