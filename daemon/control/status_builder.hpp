// SPDX-License-Identifier: Apache-2.0
// NavSnapshot + DaemonHealth -> the protocol's Status (docs/protocol.md): degrees at this edge,
// the core's state names, warnings in plain words. Pure: called on the I/O thread at the
// telemetry rate and for "status" requests.
#pragma once
#include "daemon/state/health.hpp"
#include "daemon/state/snapshot.hpp"
#include "protocol/status.hpp"

namespace navd {

protocol::Status build_status(const NavSnapshot& snap, const DaemonHealth& health);

/// The calibration part alone (also used by the calibration history).
protocol::CalibrationInfo build_calibration(const nav::CalibrationStatus& cal, const StoreHealth& store);

/// A DVL calibration in protocol units (degrees, fraction); sigma = its sigmas.
protocol::CalibrationValues calibration_values(const nav::DvlCalibration& cal);
protocol::CalibrationValues calibration_sigmas(const nav::DvlCalibration& cal);

}  // namespace navd
