// SPDX-License-Identifier: Apache-2.0
// KVH raw frame -> SI increments, with per-axis validity and plausibility checks.
// Units and delta/rate come from KvhConfig (unconfirmed defaults, see kvh_types.hpp).
#pragma once
#include <array>

#include "drivers/common/frame_result.hpp"
#include "drivers/kvh/kvh_types.hpp"

namespace drivers::kvh {

/// Fills `out` (except t_rx_ns and lost_before). Returns RejectReason::none, or
/// why the frame must be rejected: a sequence byte > 127 (malformed), a
/// valid-flagged axis that is NaN/inf or beyond the limits (implausible_value).
/// Axes flagged invalid by the status byte are zeroed and not checked.
/// Status bits 3 and 7 are documented as always 0; a set bit is kept in
/// raw.status but does not reject the sample (later firmware may use them).
RejectReason kvh_to_si(const KvhRawFrame& raw, const KvhConfig& cfg, KvhSample& out) noexcept;

/// Start-up check of a configuration; returns the reason it is unusable, or nullptr.
const char* kvh_config_error(const KvhConfig& cfg) noexcept;

/// Inverse of kvh_to_si for the encoder/simulator: SI increments over one
/// nominal period -> wire values in the configured units.
KvhRawFrame kvh_from_si(const std::array<double, 3>& dtheta_rad, const std::array<double, 3>& dv_mps,
                        const KvhConfig& cfg) noexcept;

}  // namespace drivers::kvh

// The simulator's name for the inverse conversion (see kvh_types.hpp).
namespace drivers {
using kvh::kvh_from_si;
}  // namespace drivers
