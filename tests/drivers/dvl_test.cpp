// SPDX-License-Identifier: Apache-2.0
// Water Linked DVL (TCP JSON, serial wrz) and RDI PD6: table-driven parser
// tests, split reads at every byte boundary, garbage, corrupted checksums,
// truncated frames, invalid markers, sign conventions, and round trips.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "drivers/dvl/pd6.hpp"
#include "drivers/dvl/wl_json.hpp"
#include "drivers/dvl/wl_serial.hpp"
#include "wl_json_same.hpp"

using namespace drivers;
using namespace drivers::dvl;

namespace {

std::span<const std::uint8_t> bytes(std::string_view s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

template <class Parser, class Msg>
struct Out {
  std::vector<Msg> msgs;
  RejectCounters counters;
};

template <class Parser>
auto run(const std::string& text, std::size_t cut_a = std::string::npos, std::size_t cut_b = std::string::npos) {
  Parser p;
  using Msg = std::decay_t<decltype(p.message())>;
  Out<Parser, Msg> o;
  std::vector<std::size_t> cuts;
  for (std::size_t c : {cut_a, cut_b})
    if (c != std::string::npos && c <= text.size()) cuts.push_back(c);
  cuts.push_back(text.size());
  std::size_t at = 0;
  for (std::size_t c : cuts) {
    if (c < at) c = at;
    p.feed({bytes(std::string_view(text).substr(at, c - at)), 55},
           [&](const Msg& m, std::string_view) { o.msgs.push_back(m); });
    at = c;
  }
  p.finish();
  o.counters = p.counters();
  return o;
}

// From Water Linked's JSON protocol documentation (compacted to one line).
const std::string kWlVelocity =
    R"({"time":106.3935775756836,"vx":-3.713480691658333e-05,"vy":5.703703573090024e-05,"vz":2.4990416932269e-05,"fom":0.00016016385052353144,"covariance":[[2.4471841442164077e-08,-3.3937477272871774e-09,-1.6659699175747278e-09],[-3.3937477272871774e-09,1.4654466085062268e-08,4.0409570134514183e-10],[-1.6659699175747278e-09,4.0409570134514183e-10,1.5971971523143225e-09]],"altitude":0.4949815273284912,"transducers":[{"id":0,"velocity":0.00010825289791682735,"distance":0.5568000078201294,"rssi":-30.494251251220703,"nsd":-88.73271179199219,"beam_valid":true},{"id":1,"velocity":-1.4719001228513662e-05,"distance":0.5663999915122986,"rssi":-31.095735549926758,"nsd":-89.5116958618164,"beam_valid":true},{"id":2,"velocity":2.7863150535267778e-05,"distance":0.537600040435791,"rssi":-27.180519104003906,"nsd":-96.98075103759766,"beam_valid":true},{"id":3,"velocity":1.9419496311456896e-05,"distance":0.5472000241279602,"rssi":-28.006759643554688,"nsd":-88.32147216796875,"beam_valid":false}],"velocity_valid":true,"status":0,"tracking_mode":"bottom","format":"json_v3.2","type":"velocity","time_of_validity":1638191471563017,"time_of_transmission":1638191471752336})"
    "\n";
const std::string kWlPosition =
    R"({"ts":49056.809,"x":12.43,"y":64.61,"z":1.76,"std":0.0019,"roll":0.61,"pitch":0.61,"yaw":0.61,"type":"position_local","status":0,"format":"json_v3.1"})"
    "\n";
const std::string kWlResponse =
    R"({"response_to":"set_config","success":false,"error_message":"bad speed_of_sound","result":null,"format":"json_v3.1","type":"response"})"
    "\r\n";

TEST(WlJson, DocumentationExample) {
  const auto o = run<WlJsonParser>(kWlVelocity);
  ASSERT_EQ(o.msgs.size(), 1u);
  const auto& v = std::get<WlVelocity>(o.msgs[0]);
  EXPECT_EQ(v.t_rx_ns, 55);
  EXPECT_DOUBLE_EQ(v.velocity_mps[0], -3.713480691658333e-05);
  EXPECT_DOUBLE_EQ(v.velocity_mps[2], 2.4990416932269e-05);
  EXPECT_TRUE(v.velocity_valid);
  EXPECT_TRUE(v.has_covariance);
  EXPECT_DOUBLE_EQ(v.covariance_m2ps2[0], 2.4471841442164077e-08);
  EXPECT_DOUBLE_EQ(v.covariance_m2ps2[5], 4.0409570134514183e-10);
  EXPECT_DOUBLE_EQ(v.covariance_m2ps2[8], 1.5971971523143225e-09);
  EXPECT_DOUBLE_EQ(*v.altitude_m, 0.4949815273284912);
  ASSERT_EQ(v.transducer_count, 4);
  EXPECT_EQ(v.transducers[3].id, 3);
  EXPECT_FALSE(v.transducers[3].beam_valid);
  EXPECT_DOUBLE_EQ(v.transducers[1].distance_m, 0.5663999915122986);
  EXPECT_EQ(*v.time_of_validity_us, 1638191471563017u);
  EXPECT_EQ(v.tracking_mode, TrackingMode::bottom);
}

TEST(WlJson, PositionLocalRecognisedAndResponses) {
  const auto o = run<WlJsonParser>(kWlPosition + kWlResponse);
  ASSERT_EQ(o.msgs.size(), 2u);
  EXPECT_TRUE(std::holds_alternative<WlPositionLocal>(o.msgs[0]));
  const auto& r = std::get<WlResponse>(o.msgs[1]);
  EXPECT_EQ(r.response_to_view(), "set_config");
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.error_message_view(), "bad speed_of_sound");
}

TEST(WlJson, SplitAtEveryByteBoundary) {
  const std::string text = "garbage" + kWlVelocity + kWlPosition;
  for (std::size_t a = 0; a <= text.size(); ++a) {
    const auto o = run<WlJsonParser>(text, a);
    ASSERT_EQ(o.msgs.size(), 2u) << a;
    ASSERT_EQ(o.counters.count(RejectReason::garbage), 1u) << a;
  }
}

struct BadJson {
  const char* name;
  std::string line;
  RejectReason reason;
};

class WlJsonBad : public ::testing::TestWithParam<BadJson> {};

TEST_P(WlJsonBad, Rejected) {
  const auto o = run<WlJsonParser>(GetParam().line + "\n" + kWlPosition);
  ASSERT_EQ(o.msgs.size(), 1u);  // the good line after it still decodes
  EXPECT_EQ(o.counters.count(GetParam().reason), 1u) << reject_reason_name(GetParam().reason);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, WlJsonBad,
    ::testing::Values(
        BadJson{"speed40", R"({"type":"velocity","vx":40.0,"vy":0,"vz":0,"fom":0.01,"velocity_valid":true})", RejectReason::implausible_value},
        BadJson{"speed40_invalid", R"({"type":"velocity","vx":0,"vy":-40.0,"vz":0,"fom":0.01,"velocity_valid":false})", RejectReason::implausible_value},
        BadJson{"neg_cov", R"({"type":"velocity","vx":0,"vy":0,"vz":0,"fom":0.01,"velocity_valid":true,"covariance":[[-1,0,0],[0,1,0],[0,0,1]]})", RejectReason::implausible_value},
        BadJson{"nan_text", R"({"type":"velocity","vx":NaN,"vy":0,"vz":0,"fom":0.01,"velocity_valid":true})", RejectReason::malformed},
        BadJson{"truncated", R"({"type":"velocity","vx":0.1,"vy":0)", RejectReason::malformed},
        BadJson{"missing_vz", R"({"type":"velocity","vx":0.1,"vy":0,"fom":0.01,"velocity_valid":true})", RejectReason::malformed},
        BadJson{"cov_shape", R"({"type":"velocity","vx":0,"vy":0,"vz":0,"fom":0.01,"velocity_valid":true,"covariance":[[1,0],[0,1]]})", RejectReason::malformed},
        BadJson{"vx_string", R"({"type":"velocity","vx":"0.1","vy":0,"vz":0,"fom":0.01,"velocity_valid":true})", RejectReason::malformed},
        BadJson{"unknown_type", R"({"type":"imu","x":1})", RejectReason::unknown_sentence},
        BadJson{"huge_transducer_id", R"({"type":"velocity","vx":0,"vy":0,"vz":0,"fom":0.01,"velocity_valid":true,"transducers":[{"id":3.8e13}]})", RejectReason::malformed},  // found by fuzz_wl_json
        BadJson{"five_transducers", R"({"type":"velocity","vx":0,"vy":0,"vz":0,"fom":0.01,"velocity_valid":true,"transducers":[{},{},{},{},{}]})", RejectReason::malformed}),
    [](const auto& i) { return std::string(i.param.name); });

TEST(WlJson, OverlongLineRejected) {
  const auto o = run<WlJsonParser>("{\"a\":\"" + std::string(10000, 'x') + "\"}\n" + kWlPosition);
  EXPECT_EQ(o.msgs.size(), 1u);
  EXPECT_EQ(o.counters.count(RejectReason::bad_length), 1u);
}

TEST(WlJson, CommandEncoders) {
  EXPECT_EQ(encode_wl_get_config(), "{\"command\":\"get_config\"}\n");
  EXPECT_EQ(encode_wl_trigger_ping(), "{\"command\":\"trigger_ping\"}\n");
  WlConfig c;
  c.speed_of_sound_mps = 1480;
  c.acoustic_enabled = false;
  c.range_mode = "auto";
  EXPECT_EQ(encode_wl_set_config(c),
            "{\"command\":\"set_config\",\"parameters\":{\"acoustic_enabled\":false,\"range_mode\":\"auto\","
            "\"speed_of_sound\":1480.0}}\n");
}

WlVelocity random_velocity(std::mt19937_64& rng) {
  auto U = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  WlVelocity v;
  for (auto& x : v.velocity_mps) x = std::round(U(-3, 3) * 1000) / 1000;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) v.covariance_m2ps2[static_cast<std::size_t>(r * 3 + c)] = r == c ? 1e-4 : 2e-6;
  v.has_covariance = true;
  v.fom_mps = std::round(U(0, 0.1) * 1000) / 1000;
  v.altitude_m = std::round(U(0.1, 50) * 100) / 100;
  v.velocity_valid = U(0, 1) > 0.3;
  v.status = static_cast<std::uint8_t>(U(0, 2));
  v.time_since_last_ms = std::round(U(50, 500) * 100) / 100;
  v.time_of_validity_us = static_cast<std::uint64_t>(U(1.6e15, 1.7e15));
  v.time_of_transmission_us = *v.time_of_validity_us + 1000;
  v.tracking_mode = TrackingMode::bottom;
  v.transducer_count = 4;
  for (int i = 0; i < 4; ++i) v.transducers[static_cast<std::size_t>(i)] = {i, U(-1, 1), U(0.1, 60), U(-90, -20), U(-110, -80), true};
  return v;
}

TEST(WlJson, RoundTripRandomReports) {
  std::mt19937_64 rng(11);
  for (int i = 0; i < 500; ++i) {
    const WlVelocity v = random_velocity(rng);
    const auto o = run<WlJsonParser>(encode_wl_velocity(v));
    ASSERT_EQ(o.msgs.size(), 1u);
    const auto& d = std::get<WlVelocity>(o.msgs[0]);
    EXPECT_EQ(d.velocity_mps, v.velocity_mps);
    EXPECT_EQ(d.covariance_m2ps2, v.covariance_m2ps2);
    EXPECT_EQ(d.altitude_m, v.altitude_m);
    EXPECT_EQ(d.velocity_valid, v.velocity_valid);
    EXPECT_EQ(d.time_of_validity_us, v.time_of_validity_us);
    EXPECT_EQ(d.transducers[2].distance_m, v.transducers[2].distance_m);
  }
}

// ---- serial --------------------------------------------------------------

TEST(WlSerial, DocumentationExamples) {
  const std::string text =
      "wrz,0.120,-0.400,2.000,y,1.30,1.855,1e-07;0;1.4;0;1.2;0;0.2;0;1e+09,7,14,123.00,1*50\r\n"
      "wru,0,0.070,1.10,-40,-95*9c\r"  // lone CR ends a line too
      "wrp,49056.809,0.41,0.15,1.23,0.4,53.9,13.0,19.3,0*de\n"
      "wra*" + std::string(wl_serial_frame("wra")).substr(4);
  const auto o = run<WlSerialParser>(text);
  ASSERT_EQ(o.msgs.size(), 4u) << o.counters.total_rejected();
  const auto& v = std::get<WlVelocity>(o.msgs[0]);
  EXPECT_DOUBLE_EQ(v.velocity_mps[1], -0.4);
  EXPECT_TRUE(v.velocity_valid);
  EXPECT_DOUBLE_EQ(*v.altitude_m, 1.30);
  EXPECT_DOUBLE_EQ(v.covariance_m2ps2[0], 1e-07);
  EXPECT_DOUBLE_EQ(v.covariance_m2ps2[8], 1e+09);
  EXPECT_EQ(*v.time_of_validity_us, 7u);
  EXPECT_EQ(v.status, 1);
  EXPECT_EQ(std::get<WlTransducerReport>(o.msgs[1]).transducer.rssi_dbm, -40);
  EXPECT_TRUE(std::holds_alternative<WlPositionLocal>(o.msgs[2]));
  EXPECT_TRUE(std::get<WlResponse>(o.msgs[3]).success);
}

TEST(WlSerial, CorruptedChecksumAtEveryPosition) {
  const std::string good = "wrz,0.120,-0.400,2.000,y,1.30,1.855,1e-07;0;1.4;0;1.2;0;0.2;0;1e+09,7,14,123.00,1*50";
  for (std::size_t i = 0; i < good.size(); ++i) {
    if (good[i] == '*') continue;
    std::string bad = good;
    bad[i] = bad[i] == '1' ? '2' : '1';
    const auto o = run<WlSerialParser>(bad + "\n");
    EXPECT_TRUE(o.msgs.empty()) << bad;
    EXPECT_EQ(o.counters.total_rejected(), 1u) << bad;
  }
  EXPECT_EQ(run<WlSerialParser>("wrz,1,2,3\n").counters.count(RejectReason::missing_checksum), 1u);
}

TEST(WlSerial, SplitAtEveryBoundaryAndGarbage) {
  WlVelocity v;
  v.velocity_mps = {0.5, -0.25, 0.01};
  v.velocity_valid = true;
  v.altitude_m = 3.5;
  const std::string one = encode_wl_serial_velocity(v);
  const std::string text = "\x02\x03zz" + one + "noise\r\n" + one;
  for (std::size_t a = 0; a <= text.size(); ++a) {
    const auto o = run<WlSerialParser>(text, a, a + 13);
    ASSERT_EQ(o.msgs.size(), 2u) << a;
  }
}

TEST(WlSerial, ImplausibleAndMalformed) {
  WlVelocity v;
  v.velocity_mps = {40.0, 0, 0};
  EXPECT_EQ(run<WlSerialParser>(encode_wl_serial_velocity(v)).counters.count(RejectReason::implausible_value), 1u);
  EXPECT_EQ(run<WlSerialParser>(wl_serial_frame("wrz,1,2")).counters.count(RejectReason::malformed), 1u);
  EXPECT_EQ(run<WlSerialParser>(wl_serial_frame("wrz,0.1,0.1,0.1,q,1,1,0;0;0;0;0;0;0;0;0,1,1,1,0")).counters.count(RejectReason::malformed), 1u);
  EXPECT_EQ(run<WlSerialParser>(wl_serial_frame("wrz,nan,0.1,0.1,y,1,1,0;0;0;0;0;0;0;0;0,1,1,1,0")).counters.count(RejectReason::malformed), 1u);
}

TEST(WlSerial, CommandEncoders) {
  EXPECT_EQ(encode_wl_serial_trigger_ping().substr(0, 4), "wcx*");
  WlConfig c;
  c.speed_of_sound_mps = 1450;
  c.acoustic_enabled = false;
  const std::string s = encode_wl_serial_set_config(c);
  EXPECT_EQ(s.substr(0, 14), "wcs,1450,,n,,,");  // the documented example
  EXPECT_EQ(s.back(), '\n');
}

TEST(WlSerial, RoundTripRandomReports) {
  std::mt19937_64 rng(12);
  for (int i = 0; i < 500; ++i) {
    const WlVelocity v = random_velocity(rng);
    const auto o = run<WlSerialParser>(encode_wl_serial_velocity(v));
    ASSERT_EQ(o.msgs.size(), 1u);
    const auto& d = std::get<WlVelocity>(o.msgs[0]);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(d.velocity_mps[static_cast<std::size_t>(k)], v.velocity_mps[static_cast<std::size_t>(k)], 5e-4);
    EXPECT_EQ(d.velocity_valid, v.velocity_valid);
    EXPECT_NEAR(*d.altitude_m, *v.altitude_m, 5e-3);
    EXPECT_EQ(d.time_of_validity_us, v.time_of_validity_us);
  }
}

// ---- PD6 -----------------------------------------------------------------

// Water Linked's published PD6 example output.
const std::string kPd6 =
    ":SA, +0.00, +0.00,  0.00\r\n"
    ":TS,22020812061800, 0.0, +0.0,   0.0,1475.0,  0\r\n"
    ":WI,    +0,    +0,    +0,    +0,V\r\n"
    ":WS,    +0,    +0,    +0,V\r\n"
    ":WE,    +0,    +0,    +0,V\r\n"
    ":WD,       +0.00,       +0.00,       +0.00,   0.00,  0.00\r\n"
    ":BI,  +123,  -420, +2000,    +0,A\r\n"
    ":BS,  -420,  +123, +2000,A\r\n"
    ":BE,    +0,    +0,    +0,V\r\n"
    ":BD,       +0.00,       +0.00,       +0.00,   5.32,  0.00\r\n";

TEST(Pd6, PublishedExample) {
  const auto o = run<Pd6Parser>(kPd6);
  ASSERT_EQ(o.msgs.size(), 10u) << o.counters.total_rejected();
  const auto& ts = std::get<Pd6Timing>(o.msgs[1]);
  EXPECT_EQ(ts.year, 2022);
  EXPECT_EQ(ts.day, 8);
  EXPECT_EQ(ts.hour, 12);
  EXPECT_DOUBLE_EQ(ts.sound_speed_mps, 1475.0);
  const auto& bi = std::get<Pd6Velocity>(o.msgs[6]);
  EXPECT_EQ(bi.frame, Pd6Frame::instrument);
  EXPECT_EQ(bi.track, Pd6Track::bottom);
  EXPECT_TRUE(bi.valid);
  EXPECT_DOUBLE_EQ(*bi.velocity_mps[0], 0.123);
  EXPECT_DOUBLE_EQ(*bi.velocity_mps[1], -0.420);
  EXPECT_DOUBLE_EQ(*bi.error_velocity_mps, 0.0);
  EXPECT_FALSE(std::get<Pd6Velocity>(o.msgs[2]).valid);
  EXPECT_EQ(std::get<Pd6Velocity>(o.msgs[2]).track, Pd6Track::water);
  EXPECT_DOUBLE_EQ(std::get<Pd6Distance>(o.msgs[9]).range_to_bottom_m, 5.32);
}

// Sign conventions against the frame description: PD6 reports the vehicle
// moving over the bottom; ship frame + starboard, + forward, + away from the
// bottom (up); earth frame east, north, up.
TEST(Pd6, SignConventionsShipAndEarth) {
  // Vehicle going forward at 1 m/s, sliding to starboard at 0.1 m/s and
  // descending (toward the bottom) at 0.2 m/s.
  auto o = run<Pd6Parser>(":BS,  +100, +1000,  -200,A\r\n");
  ASSERT_EQ(o.msgs.size(), 1u);
  const auto frd = ship_to_body_frd(std::get<Pd6Velocity>(o.msgs[0]));
  ASSERT_TRUE(frd);
  EXPECT_DOUBLE_EQ((*frd)[0], 1.0);   // forward
  EXPECT_DOUBLE_EQ((*frd)[1], 0.1);   // starboard = body +y
  EXPECT_DOUBLE_EQ((*frd)[2], 0.2);   // descending = body +z (down)
  // Vehicle moving north-east and climbing.
  o = run<Pd6Parser>(":BE,  +300,  +400,   +50,A\r\n");
  const auto ned = earth_to_ned(std::get<Pd6Velocity>(o.msgs[0]));
  ASSERT_TRUE(ned);
  EXPECT_DOUBLE_EQ((*ned)[0], 0.4);
  EXPECT_DOUBLE_EQ((*ned)[1], 0.3);
  EXPECT_DOUBLE_EQ((*ned)[2], -0.05);
  EXPECT_FALSE(ship_to_body_frd(std::get<Pd6Velocity>(o.msgs[0])));  // wrong frame
}

struct Pd6Case {
  const char* name;
  const char* line;
  RejectReason reason;  // none: decodes
  bool valid;
};

class Pd6Table : public ::testing::TestWithParam<Pd6Case> {};

TEST_P(Pd6Table, Markers) {
  const auto& c = GetParam();
  const auto o = run<Pd6Parser>(std::string(c.line) + "\r\n");
  if (c.reason == RejectReason::none) {
    ASSERT_EQ(o.msgs.size(), 1u) << c.line;
    if (const auto* v = std::get_if<Pd6Velocity>(&o.msgs[0])) {
      EXPECT_EQ(v->valid, c.valid) << c.line;
    }
  } else {
    EXPECT_TRUE(o.msgs.empty()) << c.line;
    EXPECT_EQ(o.counters.count(c.reason), 1u) << c.line;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, Pd6Table,
    ::testing::Values(
        Pd6Case{"bi_x_invalid", ":BI,-32768,  -420, +2000,    +0,V", RejectReason::none, false},
        Pd6Case{"bi_err_invalid", ":BI,  +123,  -420, +2000,-32768,A", RejectReason::none, true},
        Pd6Case{"bi_marker_but_A", ":BI,  +123,-32768, +2000,    +0,A", RejectReason::none, false},
        Pd6Case{"bs_all_invalid", ":BS,-32768,-32768,-32768,V", RejectReason::none, false},
        Pd6Case{"be_z_invalid", ":BE,    +0,    +0,-32768,V", RejectReason::none, false},
        Pd6Case{"ws_invalid", ":WS,-32768,-32768,-32768,V", RejectReason::none, false},
        Pd6Case{"we_valid", ":WE,   +10,   -10,    +1,A", RejectReason::none, true},
        Pd6Case{"bad_status", ":BS,  -420,  +123, +2000,X", RejectReason::malformed, false},
        Pd6Case{"speed_40", ":BS,-40000,  +123, +2000,A", RejectReason::implausible_value, false},
        Pd6Case{"few_fields", ":BS,  -420,  +123,A", RejectReason::malformed, false},
        Pd6Case{"many_fields", ":BI,  +123,  -420, +2000,    +0,   +0,A", RejectReason::malformed, false},
        Pd6Case{"non_integer", ":BI,  +1.5,  -420, +2000,    +0,A", RejectReason::malformed, false},
        Pd6Case{"bd_negative_range", ":BD,       +0.00,       +0.00,       +0.00,  -5.32,  0.00", RejectReason::implausible_value, false},
        Pd6Case{"ts_bad_month", ":TS,22130812061800, 0.0, +0.0,   0.0,1475.0,  0", RejectReason::implausible_value, false},
        Pd6Case{"sa_heading", ":SA, +0.00, +0.00, 400.00", RejectReason::implausible_value, false},
        Pd6Case{"unknown", ":XX,1,2,3", RejectReason::unknown_sentence, false}),
    [](const auto& i) { return std::string(i.param.name); });

TEST(Pd6, SplitAtEveryBoundaryGarbageAndTruncation) {
  const std::string text = "\xff\xfe" + kPd6 + ":BI,  +12";  // truncated tail
  for (std::size_t a = 0; a <= text.size(); a += 1) {
    const auto o = run<Pd6Parser>(text, a, a + 29);
    ASSERT_EQ(o.msgs.size(), 10u) << a;
    ASSERT_EQ(o.counters.count(RejectReason::garbage), 1u) << a;
    ASSERT_EQ(o.counters.count(RejectReason::bad_length), 1u) << a;  // truncated at end of stream
  }
  // A sentence cut by the next one loses only itself.
  const auto o = run<Pd6Parser>(":BI,  +12:BS,  -420,  +123, +2000,A\r\n");
  EXPECT_EQ(o.msgs.size(), 1u);
  EXPECT_EQ(o.counters.count(RejectReason::garbage), 1u);
}

}  // namespace

// ---- serial, older firmware (protocol 2.0.x): wrx / wrt --------------------
// Layout and example lines: Water Linked DVL protocol 2.0.x
// (waterlinked/waterlinked.github.io docs/dvl/dvl-protocol.md, "Velocity
// report (wrx) [Deprecated]", "Transducer report (wrt) [Deprecated]"). The
// other lines' CRC-8 (poly 0x07, init 0) was computed independently here.

TEST(WlSerialOlderFirmware, DocumentationExamplesWrxWrt) {
  const std::string text =
      "wrx,112.83,0.007,0.017,0.006,0.000,0.93,y,0*d2\r\n"
      "wrx,1075.51,0.000,0.000,0.000,2.707,-1.00,n,1*04\r\n"
      "wrt,15.00,15.20,14.90,14.20*b1\r\n"
      "wrt,14.90,15.10,14.80,-1.00*53\r\n";
  const auto o = run<WlSerialParser>(text);
  ASSERT_EQ(o.msgs.size(), 4u) << o.counters.total_rejected();
  EXPECT_EQ(o.counters.count(RejectReason::unknown_sentence), 0u);

  const auto& v = std::get<WlVelocity>(o.msgs[0]);  // the same message as wrz
  EXPECT_DOUBLE_EQ(v.time_since_last_ms, 112.83);
  EXPECT_DOUBLE_EQ(v.velocity_mps[0], 0.007);
  EXPECT_DOUBLE_EQ(v.velocity_mps[1], 0.017);
  EXPECT_DOUBLE_EQ(v.velocity_mps[2], 0.006);
  EXPECT_DOUBLE_EQ(v.fom_mps, 0.0);
  EXPECT_DOUBLE_EQ(*v.altitude_m, 0.93);
  EXPECT_TRUE(v.velocity_valid);
  EXPECT_EQ(v.status, 0);
  EXPECT_FALSE(v.has_covariance);
  EXPECT_FALSE(v.time_of_validity_us);
  EXPECT_FALSE(v.time_of_transmission_us);
  EXPECT_EQ(v.tracking_mode, TrackingMode::bottom);

  const auto& invalid = std::get<WlVelocity>(o.msgs[1]);
  EXPECT_FALSE(invalid.velocity_valid);
  EXPECT_FALSE(invalid.altitude_m);  // -1.00: no altitude
  EXPECT_EQ(invalid.status, 1);      // high temperature warning

  const auto& d = std::get<WlTransducerDistances>(o.msgs[2]);
  EXPECT_DOUBLE_EQ(*d.distance_m[0], 15.00);
  EXPECT_DOUBLE_EQ(*d.distance_m[3], 14.20);
  const auto& d4 = std::get<WlTransducerDistances>(o.msgs[3]);
  EXPECT_DOUBLE_EQ(*d4.distance_m[2], 14.80);
  EXPECT_FALSE(d4.distance_m[3]);  // transducer 4 without echo
}

TEST(WlSerialOlderFirmware, OwnLinesAndRejections) {
  const auto good = run<WlSerialParser>(
      "wrx,250.00,0.512,-0.250,0.031,0.004,12.40,y,0*14\n"
      "wrt,-1.00,-1.00,13.25,13.50*1a\n");
  ASSERT_EQ(good.msgs.size(), 2u);
  EXPECT_DOUBLE_EQ(std::get<WlVelocity>(good.msgs[0]).velocity_mps[1], -0.250);
  EXPECT_FALSE(std::get<WlTransducerDistances>(good.msgs[1]).distance_m[0]);
  EXPECT_DOUBLE_EQ(*std::get<WlTransducerDistances>(good.msgs[1]).distance_m[3], 13.50);

  // 25 m/s is no DVL velocity; the checksum is right.
  const auto fast = run<WlSerialParser>("wrx,250.00,25.000,0.000,0.000,0.004,12.40,y,0*89\n");
  EXPECT_TRUE(fast.msgs.empty());
  EXPECT_EQ(fast.counters.count(RejectReason::implausible_value), 1u);
  // Too few fields (checksums right).
  const auto short_x = run<WlSerialParser>("wrx,250.00,0.5,0.1,y,0*11\n");
  EXPECT_EQ(short_x.counters.count(RejectReason::malformed), 1u);
  const auto short_t = run<WlSerialParser>("wrt,1.0,2.0,3.0*0d\n");
  EXPECT_EQ(short_t.counters.count(RejectReason::malformed), 1u);
  // A broken checksum.
  const auto bad = run<WlSerialParser>("wrx,112.83,0.007,0.017,0.006,0.000,0.93,y,0*d3\n");
  EXPECT_EQ(bad.counters.count(RejectReason::bad_checksum), 1u);
}

TEST(WlSerialOlderFirmware, EncoderRoundTrip) {
  WlVelocity v;
  v.velocity_mps = {0.25, -0.125, 0.5};
  v.fom_mps = 0.002;
  v.altitude_m = 3.5;
  v.velocity_valid = true;
  v.time_since_last_ms = 140.5;
  const auto o = run<WlSerialParser>(encode_wl_serial_velocity_wrx(v));
  ASSERT_EQ(o.msgs.size(), 1u);
  const auto& d = std::get<WlVelocity>(o.msgs[0]);
  EXPECT_EQ(d.velocity_mps, v.velocity_mps);  // exact in 3 decimals
  EXPECT_DOUBLE_EQ(*d.altitude_m, 3.5);
  EXPECT_DOUBLE_EQ(d.time_since_last_ms, 140.5);
}

// The velocity reports' fixed-key scanner against nlohmann-json alone: the same answer on the
// documented examples, on every truncation of them and on every single-byte change (each
// printable ASCII byte and a few others at every position of the velocity report).
TEST(WlJsonScanner, DecodesExactlyAsTheGeneralParser) {
  for (const std::string& doc : {kWlVelocity, kWlPosition, kWlResponse}) {
    const std::string line = doc.substr(0, doc.find_first_of("\r\n"));
    EXPECT_TRUE(wl_test::decoders_agree(line)) << line;
    for (std::size_t n = 0; n < line.size(); ++n) ASSERT_TRUE(wl_test::decoders_agree(line.substr(0, n))) << n;
  }
  const std::string v = kWlVelocity.substr(0, kWlVelocity.find('\n'));
  static constexpr char kOdd[] = {'\0', '\t', '\n', '\\', '\x7f', '\xc3', '\xff'};
  for (std::size_t at = 0; at < v.size(); ++at) {
    std::string m = v;
    for (int ch = 0x20; ch < 0x7f; ++ch) {
      m[at] = static_cast<char>(ch);
      ASSERT_TRUE(wl_test::decoders_agree(m)) << m;
    }
    for (char ch : kOdd) {
      m[at] = ch;
      ASSERT_TRUE(wl_test::decoders_agree(m)) << at << " " << static_cast<int>(ch);
    }
  }
  // Numbers at the edges of the scanner's range, and escapes it leaves to nlohmann.
  for (const char* vx : {"0", "-0", "-0.0", "1e400", "-1e-400", "18446744073709551615", "18446744073709551616",
                         "-9223372036854775808", "-9223372036854775809", "1E+2", "01", "1.", ".5", "-", "2e"}) {
    const std::string line = std::string(R"({"type":"velocity","vx":)") + vx +
                             R"(,"vy":0,"vz":0,"fom":0.01,"velocity_valid":true,"time_of_validity":)" + vx + "}";
    EXPECT_TRUE(wl_test::decoders_agree(line)) << line;
  }
  EXPECT_TRUE(wl_test::decoders_agree(R"({"type":"velocity","vx":0,"vy":0,"vz":0,"fom":0.01,"velocity_valid":true,"tracking_mode":"w\u0061ter"})"));
  EXPECT_TRUE(wl_test::decoders_agree(R"({"type":"velocity","vx":0,"vy":0,"vz":0,"fom":0.01,"velocity_valid":true,"vx":0.5})"));
}
