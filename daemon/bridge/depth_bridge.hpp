// SPDX-License-Identifier: Apache-2.0
// Depth sensors (drivers/depth) -> nav::Depth, the pressure depth of the sensor (positive down,
// below the sea surface; the navigator applies the lever arm). sigma = depth_sigma_m, time hint
// rx_minus_latency (these sensors send no time).
//   Valeport $PRVAT: depth_m, computed by the driver from the pressure and the DepthConfig.
//   Keller function 73 P1/P2: depth_m likewise; a temperature channel is not_pressure.
//   NMEA DBT / DPT: NOT mapped. They are the water depth below a sounder's transducer (the
//   distance to the bottom under a surface vessel), not the depth of the vehicle below the
//   surface: feeding them as nav::Depth would put the vehicle on the sea floor.
//   not_vehicle_depth, so the channel can count and say why.
// Plausible depths: kMinDepthM (a sensor just above the surface, atmosphere drift) to the
// deepest ocean (drivers/nmea kMaxDepthM).
#pragma once
#include "daemon/bridge/validity_time.hpp"
#include "daemon/config/options.hpp"
#include "drivers/depth/keller.hpp"
#include "drivers/depth/prvat.hpp"
#include "nav/measurements.hpp"

namespace navd {

inline constexpr double kMinDepthM = -10.0;

class DepthBridge {
 public:
  explicit DepthBridge(const SensorOptions& sensor) : sigma_m_(sensor.depth_sigma_m), latency_s_(sensor.latency_s) {}

  BridgeResult<Bridged<nav::Depth>> map(const drivers::depth::Prvat& p) const;
  BridgeResult<Bridged<nav::Depth>> map(const drivers::depth::KellerReading& k) const;
  BridgeResult<Bridged<nav::Depth>> map(const drivers::nmea::Dbt&) const;
  BridgeResult<Bridged<nav::Depth>> map(const drivers::nmea::Dpt&) const;
  /// Any message of the PRVAT/DBT/DPT stream (monostate: nothing to map, missing_field).
  BridgeResult<Bridged<nav::Depth>> map(const drivers::depth::DepthMessage& m) const;

 private:
  BridgeResult<Bridged<nav::Depth>> depth(const std::optional<double>& depth_m, std::int64_t t_rx_ns) const;

  double sigma_m_;
  double latency_s_;
};

}  // namespace navd
