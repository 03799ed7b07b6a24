// SPDX-License-Identifier: Apache-2.0
#include "daemon/bridge/depth_bridge.hpp"

#include <cmath>
#include <type_traits>
#include <variant>

namespace navd {

using R = BridgeResult<Bridged<nav::Depth>>;

R DepthBridge::depth(const std::optional<double>& depth_m, std::int64_t t_rx_ns) const {
  if (!depth_m) return R::refused(BridgeReject::missing_field);
  if (!std::isfinite(*depth_m)) return R::refused(BridgeReject::non_finite);
  if (*depth_m < kMinDepthM || *depth_m > drivers::nmea::kMaxDepthM) return R::refused(BridgeReject::implausible_value);
  nav::Depth d;
  d.depth_m = *depth_m;
  d.sigma_m = sigma_m_;
  return R::ok({d, rx_minus_latency(t_rx_ns, latency_s_)});
}

R DepthBridge::map(const drivers::depth::Prvat& p) const { return depth(p.depth_m, p.t_rx_ns); }

R DepthBridge::map(const drivers::depth::KellerReading& k) const {
  using drivers::depth::KellerChannel;
  if (k.channel != KellerChannel::p1 && k.channel != KellerChannel::p2) return R::refused(BridgeReject::not_pressure);
  return depth(k.depth_m, k.t_rx_ns);
}

R DepthBridge::map(const drivers::nmea::Dbt&) const { return R::refused(BridgeReject::not_vehicle_depth); }
R DepthBridge::map(const drivers::nmea::Dpt&) const { return R::refused(BridgeReject::not_vehicle_depth); }

R DepthBridge::map(const drivers::depth::DepthMessage& m) const {
  return std::visit(
      [this](const auto& x) -> R {
        if constexpr (std::is_same_v<std::decay_t<decltype(x)>, std::monostate>) return R::refused(BridgeReject::missing_field);
        else return map(x);
      },
      m);
}

}  // namespace navd
