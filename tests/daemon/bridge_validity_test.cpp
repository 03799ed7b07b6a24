// SPDX-License-Identifier: Apache-2.0
// Time hints (daemon/bridge/validity_time.hpp): the rx-based estimate, the UTC mapping, and the
// agreement check of an untrusted sensor clock.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "daemon/bridge/validity_time.hpp"

namespace {

using navd::ValidityTime;

TEST(ValidityTime, RxMinusLatency) {
  const ValidityTime w = navd::rx_minus_latency(5'000'000'000, 0.125);
  EXPECT_EQ(w.source, ValidityTime::Source::rx_minus_latency);
  EXPECT_EQ(w.latency_ns, 125'000'000);
  EXPECT_FALSE(w.is_utc());
  EXPECT_EQ(w.rx_based().ns, 4'875'000'000);
  // A mapping offered for a non-UTC hint is ignored.
  const navd::ResolvedTime r = navd::resolve_validity(w, 1);
  EXPECT_EQ(r.t.ns, 4'875'000'000);
  EXPECT_FALSE(r.from_utc);
}

TEST(ValidityTime, UtcThroughTheMappingElseTheFallback) {
  ValidityTime w = navd::rx_minus_latency(5'000'000'000, 0.1);
  w.source = ValidityTime::Source::utc_time_of_day;
  w.utc_ns = 43'200'000'000'000;
  EXPECT_TRUE(w.is_utc());
  navd::ResolvedTime r = navd::resolve_validity(w, 4'950'000'000);
  EXPECT_EQ(r.t.ns, 4'950'000'000);
  EXPECT_TRUE(r.from_utc);
  r = navd::resolve_validity(w, std::nullopt);  // clock model has no UTC yet
  EXPECT_EQ(r.t.ns, 4'900'000'000);
  EXPECT_FALSE(r.from_utc);
  EXPECT_FALSE(r.utc_disagreed);
}

TEST(ValidityTime, UntrustedClockMustAgree) {
  ValidityTime w = navd::rx_minus_latency(10'000'000'000, 0.2);  // rx-based: 9.8 s
  w.source = ValidityTime::Source::utc_unix;
  w.max_utc_disagreement_ns = 500'000'000;
  navd::ResolvedTime r = navd::resolve_validity(w, 9'400'000'000);  // 0.4 s apart: agrees
  EXPECT_TRUE(r.from_utc);
  EXPECT_EQ(r.t.ns, 9'400'000'000);
  r = navd::resolve_validity(w, 10'400'000'000);  // 0.6 s apart: DVL clock not synced
  EXPECT_FALSE(r.from_utc);
  EXPECT_TRUE(r.utc_disagreed);
  EXPECT_EQ(r.t.ns, 9'800'000'000);
  w.max_utc_disagreement_ns = -1;  // trusted (tov_policy always)
  EXPECT_TRUE(navd::resolve_validity(w, 20'000'000'000).from_utc);
}

TEST(BridgeReject, EveryReasonHasItsOwnName) {
  std::set<std::string> names;
  for (std::size_t i = 0; i < navd::kBridgeRejectCount; ++i)
    names.insert(navd::to_string(static_cast<navd::BridgeReject>(i)));
  EXPECT_EQ(names.size(), navd::kBridgeRejectCount);
  EXPECT_EQ(names.count("unknown"), 0u);
  EXPECT_STREQ(navd::to_string(navd::BridgeReject::no_fix), "no_fix");
  EXPECT_STREQ(navd::to_string(ValidityTime::Source::rx_minus_sensor_latency), "rx_minus_sensor_latency");
}

}  // namespace
