// SPDX-License-Identifier: Apache-2.0
#include "daemon/record/history_update.hpp"

#include <algorithm>
#include <iterator>
#include <utility>
#include <vector>

namespace navd::record {

namespace {

void drop_below(HistoryUpdate& h, std::uint64_t oldest_row) {
  if (oldest_row <= h.first_row) return;
  const auto n = static_cast<std::ptrdiff_t>(
      std::min<std::uint64_t>(oldest_row - h.first_row, std::min(h.history.samples.size(), h.history.track.size())));
  h.history.samples.erase(h.history.samples.begin(), h.history.samples.begin() + n);
  h.history.track.erase(h.history.track.begin(), h.history.track.begin() + n);
  h.first_row += static_cast<std::uint64_t>(n);
}

}  // namespace

void extend(HistoryUpdate& into, HistoryUpdate&& next) {
  if (next.replace) {
    into = std::move(next);
    drop_below(into, into.oldest_row);
    return;
  }
  std::vector<protocol::HistorySample> samples = std::move(next.history.samples);
  std::vector<protocol::TrackPoint> track = std::move(next.history.track);
  const bool follows = next.first_row == into.first_row + into.history.samples.size() &&
                       into.history.samples.size() == into.history.track.size();
  // The header from `next` (whatever fields History has), the rows kept from `into`.
  next.history.samples = std::move(into.history.samples);
  next.history.track = std::move(into.history.track);
  into.history = std::move(next.history);
  if (!follows) {
    into.history.samples.clear();
    into.history.track.clear();
    into.first_row = next.first_row;
  }
  into.history.samples.insert(into.history.samples.end(), std::make_move_iterator(samples.begin()),
                              std::make_move_iterator(samples.end()));
  into.history.track.insert(into.history.track.end(), std::make_move_iterator(track.begin()),
                            std::make_move_iterator(track.end()));
  into.oldest_row = next.oldest_row;
  drop_below(into, into.oldest_row);
}

}  // namespace navd::record
