// SPDX-License-Identifier: Apache-2.0
// `navsim export --wire`: the sensor streams as the real sensors' wire formats,
// written with the drivers' own encoders so that the daemon can later be fed by the simulator:
//   imu.kvh       KVH 1750 format A binary, one 36-byte frame per IMU sample: delta angle in rad
//                 and delta velocity in m/s per sample (KvhConfig gyro_mode delta, angle_unit rad,
//                 accel_mode delta_velocity_mps, data_rate_hz = IMU rate: wire_kvh_config()),
//                 float32, status 0x77 (all axes good), 7-bit sequence counter = sample index % 128.
//   gnss.nmea     NMEA 0183, talker GP, per GNSS epoch GGA, RMC, GST, ZDA. UTC = utc_start + the
//                 simulated time. Altitude: MSL with the scenario's geoid separation ([gnss]
//                 geoid_separation_m): altitude + separation = the ellipsoidal height. RMC speed/course only when the scenario
//                 has GNSS velocity on (else empty fields: the receiver reports no Doppler). GST:
//                 sigma lat/lon/alt = the fix's sigma_ned, ellipse = the larger/smaller of n, e.
//                 Outage epochs (GNSS on, epoch inside an outage): GGA with quality 0 and no
//                 position, RMC status V mode N, ZDA; no GST. With GNSS off: an empty file.
//   dvl.jsonl     Water Linked DVL-A50 JSON "velocity" reports (drivers/dvl encoder), one per DVL
//                 sample: vx vy vz (DVL frame), velocity_valid, fom and a diagonal covariance from
//                 the DVL spec (sigma = fraction * |v| + floor per axis; both 0 on invalid
//                 reports), altitude above the scenario's flat seabed ([dvl] water_depth_m; none
//                 when 0), time = ms since the previous report,
//                 time_of_validity = time_of_transmission = the UTC time in Unix microseconds.
//   depth.prvat   Valeport $PRVAT, one per depth sample: pressure (absolute, dbar, DepthConfig
//                 defaults: wire_depth_config()) from the depth, no altitude field.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

#include "drivers/depth/pressure_depth.hpp"
#include "drivers/kvh/kvh_types.hpp"
#include "drivers/nmea/fields.hpp"
#include "sim/scenario.hpp"
#include "sim/sensor_streams.hpp"

namespace sim {

/// 2026-01-01T00:00:00Z in Unix ns.
inline constexpr std::int64_t kDefaultWireUtcStartNs = 1'767'225'600LL * 1'000'000'000LL;

struct WireOptions {
  std::int64_t utc_start_unix_ns = kDefaultWireUtcStartNs;  ///< UTC of simulated time 0
  std::int16_t kvh_temperature = 25;                        ///< KVH temperature field (deg C)
};

struct WireCounts {
  std::size_t kvh_frames = 0;
  std::size_t gnss_fixes = 0;       ///< epochs with a fix (= gnss.csv rows)
  std::size_t gnss_no_fix = 0;      ///< outage epochs (GGA quality 0)
  std::size_t nmea_sentences = 0;
  std::size_t dvl_reports = 0;
  std::size_t depth_sentences = 0;
};

/// A Unix time as the NMEA and Water Linked encoders want it: time of day, date, Unix microseconds.
struct WireUtc {
  drivers::nmea::TimeOfDay tod;
  drivers::nmea::Date date;
  std::int64_t unix_us = 0;  ///< floored
};
WireUtc wire_utc(std::int64_t unix_ns);

/// "YYYY-MM-DDTHH:MM:SS[.fff]Z" or Unix seconds ("1767225600", "1767225600.25") -> Unix ns.
/// Throws std::invalid_argument.
std::int64_t parse_wire_utc_start(const std::string& text);

/// The configuration a KVH reader must use for imu.kvh.
drivers::KvhConfig wire_kvh_config(const SensorStreams& st);
/// The depth configuration depth.prvat's pressures were made with.
drivers::depth::DepthConfig wire_depth_config();

/// Writes imu.kvh, gnss.nmea, dvl.jsonl and depth.prvat into dir (created if needed).
/// Throws std::runtime_error on I/O failure or a value an encoder refuses.
WireCounts export_wire(const Scenario& sc, const SensorStreams& st, const std::string& dir,
                       const WireOptions& opt = {});

}  // namespace sim
