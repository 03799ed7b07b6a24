// SPDX-License-Identifier: Apache-2.0
// The plots' history on its way into the calibration checkpoint without copying all of it on
// the I/O thread: the rows are numbered in the order they were sampled, and each checkpoint
// hands the writer thread only the rows sampled since the one before (with the header fields),
// or all of them again when earlier rows changed (a new calibration, a restore, a time shift).
// The writer keeps the whole history and extends it.
#pragma once
#include <cstdint>

#include "protocol/history.hpp"

namespace navd::record {

struct HistoryUpdate {
  /// Every header field, and in samples/track the rows numbered first_row, first_row + 1, ...
  protocol::History history;
  /// The rows replace the history the writer has; otherwise they extend it (they follow its last).
  bool replace = true;
  std::uint64_t first_row = 0;
  /// Rows numbered below it have left the history's ring: the writer drops them too.
  std::uint64_t oldest_row = 0;
};

/// Applies `next` to `into` (a history built from updates, replace = true): `into` takes next's
/// header fields and rows. Rows that do not follow into's last start it over from next's first.
void extend(HistoryUpdate& into, HistoryUpdate&& next);

}  // namespace navd::record
