// SPDX-License-Identifier: Apache-2.0
// The NMEA sentences of every configured output, composed after every navigation step from
// that step's snapshot. The navigation thread (live) and the replay both run this after each
// IMU sample with the sample's own UTC and receive stamp, so a replay of a recording writes
// the bytes the live run sent, whatever the I/O thread's timing was.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "daemon/config/options.hpp"
#include "daemon/state/snapshot.hpp"
#include "daemon/output/nmea_composer.hpp"

namespace navd {

class StepOutputs {
 public:
  /// One composer per output; an output whose options the composer refuses composes nothing
  /// (the I/O thread reports it when it fails to start that output).
  explicit StepOutputs(const std::vector<NmeaOutputOptions>& outputs);

  std::size_t size() const { return composers_.size(); }

  /// Composes every output's sentences due at this step and calls emit(output_index, batch)
  /// for each output that has any. utc_unix_ns: the UTC of the snapshot's solution time;
  /// now_ns: the receive stamp of the IMU sample that made the step.
  template <class Emit>
  void compose(const NavSnapshot& snap, std::optional<std::int64_t> utc_unix_ns, std::int64_t now_ns, Emit&& emit) {
    for (std::size_t i = 0; i < composers_.size(); ++i) {
      if (!composers_[i]) continue;
      batch_.clear();
      composers_[i]->compose(snap, utc_unix_ns, now_ns, batch_);
      if (!batch_.text.empty() || batch_.refused > 0) emit(i, batch_);
    }
  }

 private:
  std::vector<std::optional<NmeaComposer>> composers_;
  NmeaBatch batch_;
};

}  // namespace navd
