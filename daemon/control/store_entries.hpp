// SPDX-License-Identifier: Apache-2.0
// The calibration store's history (daemon/record/calibration_store.hpp) as the health's plain
// entries for the Status: only the newest few, so the telemetry line stays small at 10 Hz (the
// full history is in calibration.toml; Status `calibration.store.history` counts it).
#pragma once
#include <cstddef>
#include <vector>

#include "daemon/state/health.hpp"
#include "daemon/record/calibration_store.hpp"

namespace navd {

/// Entries the Status carries (docs/protocol.md, `calibration.store.entries`).
inline constexpr std::size_t kStatusStoreEntries = 8;

/// The newest `newest` entries of `stored.history`, oldest first.
std::vector<StoreEntryHealth> store_entries(const record::StoredCalibration& stored,
                                            std::size_t newest = kStatusStoreEntries);

}  // namespace navd
