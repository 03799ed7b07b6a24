// SPDX-License-Identifier: Apache-2.0
// The bytes of each simulated sensor message, made with the drivers' own encoders; used by both
// `navsim export --wire` (sim/wire_export.hpp) and `navsim emulate` (sim/emulate/), so a recording
// and a live emulated run carry the very same sentences:
//   KVH 1750 format A frame per IMU sample (wire_kvh_config: delta angle rad, delta velocity m/s)
//   GNSS epoch: GPGGA, GPRMC, [GPVTG,] GPGST, GPZDA. RMC (and VTG) carry speed and course when the
//     receiver has a velocity (from Doppler). A no-fix epoch (outage): GGA quality 0, RMC V /
//     mode N, VTG mode N without values, ZDA; no GST.
//   Water Linked "velocity" report: time_of_validity = the ping's UTC, time_of_transmission =
//     the report's UTC, diagonal covariance sigma = frac |v| + floor, altitude when known.
//   Valeport $PRVAT pressure (wire_depth_config) from the depth.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "drivers/kvh/kvh_types.hpp"
#include "nav/measurements.hpp"
#include "sim/aiding_models.hpp"

namespace sim {

/// One KVH frame (kKvhLenA bytes); seq is the 7-bit sequence counter.
std::array<std::uint8_t, drivers::kKvhLenA> kvh_frame(const nav::ImuSample& s, std::uint8_t seq,
                                                      const drivers::KvhConfig& cfg, std::int16_t temperature_c = 25);

/// Whether a GNSS epoch carries a VTG: real receivers send it (the emulator does); the
/// `export --wire` format is GGA RMC GST ZDA.
enum class WithVtg : bool { no, yes };

/// A GNSS receiver epoch at utc_unix_ns. fix == nullptr: no fix. velocity: antenna NED velocity
/// (speed and course in RMC/VTG), absent = empty fields. Throws std::runtime_error naming the
/// sentence if an encoder refuses a value (NaN, out of range).
std::string gnss_epoch(std::int64_t utc_unix_ns, const nav::GnssPosition* fix,
                       const std::optional<nav::Vec3>& velocity_n_mps, WithVtg vtg = WithVtg::yes);

/// One JSON line (with '\n').
std::string dvl_report(const nav::DvlVelocity& d, const DvlOptions& spec, std::int64_t validity_utc_unix_ns,
                       std::int64_t transmission_utc_unix_ns, double time_since_last_ms);

/// One $PRVAT sentence (with CR LF).
std::string depth_sentence(const nav::Depth& d);

}  // namespace sim
