// SPDX-License-Identifier: Apache-2.0
// NmeaComposer: quality and mode per navigation state, no time-tagged sentence without UTC,
// rates and phase alignment, the reference-point lever arm by hand, and every sentence
// <= 82 bytes with a valid checksum that the drivers' own decoder reads back.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "daemon/output/nmea_composer.hpp"
#include "daemon/output/prdid_encoder.hpp"
#include "daemon/output/reference_point.hpp"
#include "drivers/nmea/decode.hpp"
#include "drivers/nmea/sentence.hpp"
#include "nav/earth.hpp"

namespace {

using namespace navd;
namespace nmea = drivers::nmea;
constexpr double kDeg = M_PI / 180.0;
// 2025-06-17 10:15:00 UTC.
constexpr std::int64_t kUtc0Ns = 1750155300LL * 1'000'000'000LL;
constexpr std::int64_t kSolT0Ns = 5'000'000'000LL;  // the solution's monotonic time at kUtc0Ns

NavSnapshot snapshot(NavMode mode) {
  NavSnapshot s;
  s.mode = mode;
  nav::Solution& sol = s.solution;
  sol.t.ns = kSolT0Ns;
  sol.phase = nav::AlignPhase::Navigating;
  sol.position = {43.5 * kDeg, 10.3 * kDeg, -5.0};
  sol.velocity_n_mps = nav::Vec3(1.0, 0.5, 0.0);
  sol.rpy_rad = nav::Vec3(1.0 * kDeg, -2.0 * kDeg, 90.0 * kDeg);
  sol.sigma_position_ned_m = nav::Vec3(0.8, 0.6, 1.2);
  sol.sigma_velocity_ned_mps = nav::Vec3(0.02, 0.02, 0.03);
  sol.sigma_attitude_rad = nav::Vec3(0.01, 0.02, 0.1) * kDeg;
  return s;
}

struct Parsed {
  std::string type;  // GGA, RMC, ..., PASHR, PRDID
  std::string raw;
  nmea::Message msg;
  std::vector<std::string> fields;
};

/// Splits a batch, checks length/checksum/CR LF of each sentence, decodes it.
std::vector<Parsed> parse(const NmeaBatch& b) {
  std::vector<Parsed> out;
  std::string_view text = b.text;
  while (!text.empty()) {
    const std::size_t end = text.find("\r\n");
    EXPECT_NE(end, std::string_view::npos) << "sentence without CR LF: " << text;
    if (end == std::string_view::npos) break;
    const std::string_view line = text.substr(0, end);
    EXPECT_LE(end + 2, nmea::kMaxOutputLength) << line;
    nmea::Sentence s;
    EXPECT_EQ(nmea::split_sentence(line, nmea::ChecksumPolicy::require, s), drivers::RejectReason::none) << line;
    Parsed p;
    p.raw = std::string(line);
    p.type = std::string(s.formatter);
    for (std::size_t i = 0; i < s.field_count; ++i) p.fields.emplace_back(s.field(i));
    if (p.type != "PRDID") {
      nmea::FieldCounters issues;
      EXPECT_EQ(nmea::decode(s, 0, p.msg, issues), drivers::RejectReason::none) << line;
      EXPECT_EQ(issues.total(), 0u) << "our own sentence has a malformed field: " << line;
    }
    out.push_back(std::move(p));
    text.remove_prefix(end + 2);
  }
  EXPECT_EQ(out.size(), b.sentences);
  return out;
}

std::map<std::string, Parsed> by_type(const std::vector<Parsed>& v) {
  std::map<std::string, Parsed> m;
  for (const auto& p : v) m[p.type] = p;
  return m;
}

NmeaOutputOptions all_sentences_1hz() {
  NmeaOutputOptions o;
  for (const char* t : {"GGA", "RMC", "VTG", "HDT", "ZDA", "GST", "PASHR", "PRDID"}) o.sentences.push_back({t, 1.0, "IN"});
  return o;
}

/// The first call on a time base only sets the schedule's slots: call it one second earlier.
void prime(NmeaComposer& c, const NavSnapshot& s, std::optional<std::int64_t> utc) {
  NavSnapshot earlier = s;
  earlier.solution.t.ns -= 1'000'000'000LL;
  NmeaBatch b;
  c.compose(earlier, utc ? std::optional<std::int64_t>(*utc - 1'000'000'000LL) : std::nullopt,
            earlier.solution.t.ns, b);
  EXPECT_EQ(b.sentences, 0u);
}

std::map<std::string, Parsed> compose_once(NavMode mode, const NmeaOutputOptions& o = all_sentences_1hz(),
                                           std::optional<std::int64_t> utc = kUtc0Ns,
                                           void (*edit)(NavSnapshot&) = nullptr) {
  NmeaComposer c(o);
  NavSnapshot s = snapshot(mode);
  if (edit) edit(s);
  prime(c, s, utc);
  NmeaBatch b;
  c.compose(s, utc, s.solution.t.ns, b);
  return by_type(parse(b));
}

TEST(OutputComposer, NothingBeforeAlignmentButZdaWithUtc) {
  for (NavMode m : {NavMode::waiting, NavMode::aligning}) {
    auto none = compose_once(m, all_sentences_1hz(), std::nullopt);
    EXPECT_TRUE(none.empty());
    auto with_utc = compose_once(m);
    ASSERT_EQ(with_utc.size(), 1u);
    const auto& zda = std::get<nmea::Zda>(with_utc.at("ZDA").msg);
    EXPECT_EQ(zda.date, (nmea::Date{2025, 6, 17}));
    EXPECT_EQ(zda.utc->ns, (10 * 3600 + 15 * 60) * 1'000'000'000LL);
  }
  // Mode navigating but the core still in fine alignment: not aligned either.
  auto fine = compose_once(NavMode::navigating, all_sentences_1hz(), kUtc0Ns,
                           [](NavSnapshot& s) { s.solution.phase = nav::AlignPhase::Fine; });
  ASSERT_EQ(fine.size(), 1u);
  EXPECT_TRUE(fine.count("ZDA"));
}

TEST(OutputComposer, GgaAltitudeIsMeanSeaLevelWithTheReceiversGeoidSeparation) {
  // The solution's ellipsoidal height -5 m; the receiver's separation 47.3 m off Livorno: GGA
  // says MSL -52.3 m and separation 47.3 m, which add back to the ellipsoidal height.
  auto m = compose_once(NavMode::navigating, all_sentences_1hz(), kUtc0Ns,
                        [](NavSnapshot& s) { s.gnss_geoid_separation_m = 47.3; });
  const auto& gga = std::get<nmea::Gga>(m.at("GGA").msg);
  ASSERT_TRUE(gga.alt_msl_m && gga.geoid_sep_m);
  EXPECT_NEAR(*gga.alt_msl_m, -52.3, 0.005);
  EXPECT_NEAR(*gga.geoid_sep_m, 47.3, 0.005);
  EXPECT_NEAR(*gga.alt_msl_m + *gga.geoid_sep_m, -5.0, 0.01);
}

TEST(OutputComposer, NavigatingClaimsGnssQuality) {
  auto m = compose_once(NavMode::navigating);
  ASSERT_EQ(m.size(), 8u);
  const auto& gga = std::get<nmea::Gga>(m.at("GGA").msg);
  EXPECT_EQ(gga.fix_quality, 1);
  ASSERT_TRUE(gga.position);
  EXPECT_NEAR(gga.position->lat_deg, 43.5, 1e-6);
  EXPECT_NEAR(gga.position->lon_deg, 10.3, 1e-6);
  EXPECT_NEAR(*gga.alt_msl_m, -5.0, 0.005);
  EXPECT_NEAR(*gga.geoid_sep_m, 0.0, 1e-9);
  const auto& rmc = std::get<nmea::Rmc>(m.at("RMC").msg);
  EXPECT_TRUE(rmc.valid);
  EXPECT_EQ(rmc.mode, 'A');
  EXPECT_NEAR(*rmc.speed_mps, std::hypot(1.0, 0.5), 0.005 * nmea::kKnotToMps);
  EXPECT_NEAR(*rmc.course_deg, std::atan2(0.5, 1.0) / kDeg, 0.005);
  const auto& vtg = std::get<nmea::Vtg>(m.at("VTG").msg);
  EXPECT_EQ(vtg.mode, 'A');
  EXPECT_NEAR(*std::get<nmea::Hdt>(m.at("HDT").msg).heading_deg, 90.0, 0.005);
  const auto& gst = std::get<nmea::Gst>(m.at("GST").msg);
  EXPECT_NEAR(*gst.rms_m, 1.0, 0.005);  // hypot(0.8, 0.6)
  EXPECT_NEAR(*gst.sigma_major_m, 0.8, 0.005);
  EXPECT_NEAR(*gst.sigma_minor_m, 0.6, 0.005);
  EXPECT_NEAR(*gst.orientation_deg, 0.0, 0.005);
  EXPECT_NEAR(*gst.sigma_alt_m, 1.2, 0.005);
  const auto& pashr = std::get<nmea::Pashr>(m.at("PASHR").msg);
  EXPECT_NEAR(*pashr.roll_deg, 1.0, 0.005);
  EXPECT_NEAR(*pashr.pitch_deg, -2.0, 0.005);
  EXPECT_NEAR(*pashr.heading_deg, 90.0, 0.005);
  EXPECT_FALSE(pashr.heave_m);
  // At heading 90 deg the roll axis points east: sigma roll = sigma tilt E, pitch = tilt N.
  EXPECT_NEAR(*pashr.roll_sigma_deg, 0.02, 0.0005);
  EXPECT_NEAR(*pashr.pitch_sigma_deg, 0.01, 0.0005);
  EXPECT_NEAR(*pashr.heading_sigma_deg, 0.1, 0.0005);
  EXPECT_EQ(*pashr.gnss_quality, 1u);
  EXPECT_EQ(*pashr.ins_status, 1u);
  const auto& prdid = m.at("PRDID").fields;
  ASSERT_EQ(prdid.size(), 3u);
  EXPECT_EQ(prdid[0], "-2.00");
  EXPECT_EQ(prdid[1], "1.00");
  EXPECT_EQ(prdid[2], "90.00");
}

TEST(OutputComposer, GgaCarriesTheReceiversSatellitesAndHdopWhileItsFixesAreUsed) {
  const auto with_receiver = [](NavSnapshot& s) {
    s.gnss_satellites = 9;
    s.gnss_hdop = 0.8;
  };
  auto m = compose_once(NavMode::navigating, all_sentences_1hz(), kUtc0Ns, with_receiver);
  const auto& gga = std::get<nmea::Gga>(m.at("GGA").msg);
  ASSERT_TRUE(gga.satellites);
  EXPECT_EQ(*gga.satellites, 9u);
  ASSERT_TRUE(gga.hdop);
  EXPECT_NEAR(*gga.hdop, 0.8, 0.05);
  // Dead reckoning: no receiver in the solution, so neither is claimed.
  auto dr = compose_once(NavMode::dead_reckoning, all_sentences_1hz(), kUtc0Ns, with_receiver);
  const auto& gga_dr = std::get<nmea::Gga>(dr.at("GGA").msg);
  EXPECT_FALSE(gga_dr.satellites);
  EXPECT_FALSE(gga_dr.hdop);
  // A receiver that did not report them, or reported nonsense: empty fields, the sentence still sent.
  auto absurd = compose_once(NavMode::navigating, all_sentences_1hz(), kUtc0Ns, [](NavSnapshot& s) {
    s.gnss_satellites = 400;
    s.gnss_hdop = std::nan("");
  });
  const auto& gga_absurd = std::get<nmea::Gga>(absurd.at("GGA").msg);
  EXPECT_FALSE(gga_absurd.satellites);
  EXPECT_FALSE(gga_absurd.hdop);
  EXPECT_TRUE(gga_absurd.position);
}

TEST(OutputComposer, DeadReckoningAndFreeInertialSayEstimated) {
  for (NavMode mode : {NavMode::dead_reckoning, NavMode::free_inertial}) {
    auto m = compose_once(mode);
    ASSERT_EQ(m.size(), 8u);
    const auto& gga = std::get<nmea::Gga>(m.at("GGA").msg);
    EXPECT_EQ(gga.fix_quality, 6);
    EXPECT_TRUE(gga.position);
    const auto& rmc = std::get<nmea::Rmc>(m.at("RMC").msg);
    EXPECT_TRUE(rmc.valid);
    EXPECT_EQ(rmc.mode, 'E');
    EXPECT_EQ(std::get<nmea::Vtg>(m.at("VTG").msg).mode, 'E');
    EXPECT_EQ(*std::get<nmea::Pashr>(m.at("PASHR").msg).gnss_quality, 0u);
  }
}

void check_invalid_position(const std::map<std::string, Parsed>& m) {
  const auto& gga = std::get<nmea::Gga>(m.at("GGA").msg);
  EXPECT_EQ(gga.fix_quality, 0);
  EXPECT_FALSE(gga.position);
  EXPECT_FALSE(gga.alt_msl_m);
  const auto& rmc = std::get<nmea::Rmc>(m.at("RMC").msg);
  EXPECT_FALSE(rmc.valid);
  EXPECT_EQ(rmc.mode, 'N');
  EXPECT_FALSE(rmc.position);
  const auto& vtg = std::get<nmea::Vtg>(m.at("VTG").msg);
  EXPECT_EQ(vtg.mode, 'N');
  EXPECT_FALSE(vtg.speed_mps);
}

TEST(OutputComposer, InvalidSolutionClaimsNoPosition) {
  // Horizontal sigma above max_horizontal_sigma_m (1000 m by default): 800 x 800 -> 1131 m.
  auto big = compose_once(NavMode::free_inertial, all_sentences_1hz(), kUtc0Ns,
                          [](NavSnapshot& s) { s.solution.sigma_position_ned_m = nav::Vec3(800, 800, 5); });
  check_invalid_position(big);
  EXPECT_TRUE(big.count("HDT"));  // attitude is still good after a long free-inertial run
  EXPECT_NEAR(*std::get<nmea::Gst>(big.at("GST").msg).rms_m, std::hypot(800.0, 800.0), 0.005);

  auto nan = compose_once(NavMode::navigating, all_sentences_1hz(), kUtc0Ns,
                          [](NavSnapshot& s) { s.solution.position.lat_rad = std::nan(""); });
  check_invalid_position(nan);
  EXPECT_FALSE(nan.count("GST"));

  // Attitude not finite: no HDT, PASHR, PRDID.
  auto att = compose_once(NavMode::navigating, all_sentences_1hz(), kUtc0Ns,
                          [](NavSnapshot& s) { s.solution.rpy_rad.z() = INFINITY; });
  EXPECT_FALSE(att.count("HDT"));
  EXPECT_FALSE(att.count("PASHR"));
  EXPECT_FALSE(att.count("PRDID"));
  check_invalid_position(att);

  // A stale solution (the navigation thread stopped publishing) is not a position.
  NmeaComposer c(all_sentences_1hz());
  NavSnapshot s = snapshot(NavMode::navigating);
  prime(c, s, kUtc0Ns);
  NmeaBatch b;
  c.compose(s, kUtc0Ns, s.solution.t.ns + 2 * kMaxSolutionAgeNs, b);
  check_invalid_position(by_type(parse(b)));

  // A configured limit.
  NmeaOutputOptions o = all_sentences_1hz();
  o.max_horizontal_sigma_m = 0.5;
  check_invalid_position(compose_once(NavMode::navigating, o));
}

TEST(OutputComposer, NoTimeTaggedSentenceWithoutUtc) {
  for (NavMode mode : {NavMode::navigating, NavMode::dead_reckoning}) {
    auto m = compose_once(mode, all_sentences_1hz(), std::nullopt);
    EXPECT_EQ(m.size(), 3u);
    EXPECT_TRUE(m.count("HDT"));
    EXPECT_TRUE(m.count("VTG"));
    EXPECT_TRUE(m.count("PRDID"));
  }
}

TEST(OutputComposer, DefaultRatesAndPhaseAlignment) {
  NmeaOutputOptions o;  // default set
  std::map<std::string, int> count;
  std::string first_text;
  for (int run = 0; run < 2; ++run) {
    NmeaComposer c(o);
    NavSnapshot s = snapshot(NavMode::navigating);
    std::string text;
    // 3 s of 100 Hz steps on the 10 ms grid, starting 0.34 s into a UTC second: each sentence
    // goes with the first step at or after its boundary, i.e. exactly on it.
    for (int k = 0; k < 300; ++k) {
      const std::int64_t dt = 340'000'000LL + k * 10'000'000LL;
      s.solution.t.ns = kSolT0Ns + dt;
      NmeaBatch b;
      c.compose(s, kUtc0Ns + dt, s.solution.t.ns, b);
      text += b.text;
      if (run == 0)
        for (const auto& p : parse(b)) {
          ++count[p.type];
          if (p.type == "GGA") {
            // 10 Hz on whole tenths of the UTC second: hhmmss.s0
            EXPECT_EQ(p.fields[0].back(), '0') << p.raw;
          }
          if (p.type == "ZDA") {
            EXPECT_EQ(p.fields[0].substr(6), ".00") << p.raw;  // on the second
          }
        }
    }
    if (run == 0) first_text = text;
    else EXPECT_EQ(text, first_text);  // deterministic: same input, same bytes
  }
  // 0.34 .. 3.33 s: the first call sets the slots, then one sentence per boundary crossed.
  EXPECT_EQ(count["GGA"], 30);    // 0.4 ... 3.3
  EXPECT_EQ(count["HDT"], 30);
  EXPECT_EQ(count["PASHR"], 30);
  EXPECT_EQ(count["ZDA"], 3);     // 1.0, 2.0, 3.0
  EXPECT_EQ(count["RMC"], 3);
  EXPECT_EQ(count["VTG"], 3);
  EXPECT_EQ(count["GST"], 3);
  EXPECT_EQ(count.size(), 7u);    // no PRDID by default
}

TEST(OutputComposer, ConfiguredRateAndTalker) {
  NmeaOutputOptions o;
  o.sentences = {{"GGA", 5.0, "GP"}};
  NmeaComposer c(o);
  NavSnapshot s = snapshot(NavMode::navigating);
  int n = 0;
  for (int k = 0; k <= 100; ++k) {  // 1 s at 100 Hz from a whole second (k = 0 sets the slots)
    s.solution.t.ns = kSolT0Ns + k * 10'000'000LL;
    NmeaBatch b;
    c.compose(s, kUtc0Ns + k * 10'000'000LL, s.solution.t.ns, b);
    for (const auto& p : parse(b)) {
      EXPECT_EQ(p.raw.substr(0, 6), "$GPGGA");
      EXPECT_EQ((k * 10) % 200, 0) << "GGA at " << k * 10 << " ms";
      ++n;
    }
  }
  EXPECT_EQ(n, 5);
}

TEST(OutputComposer, RefusesBadSchedules) {
  NmeaOutputOptions o;
  o.name = "bridge";
  o.sentences = {{"GGX", 1.0, "IN"}};
  EXPECT_THROW(NmeaComposer{o}, std::invalid_argument);
  o.sentences = {{"GGA", 0.0, "IN"}};
  EXPECT_THROW(NmeaComposer{o}, std::invalid_argument);
  o.sentences = {{"GGA", std::nan(""), "IN"}};
  EXPECT_THROW(NmeaComposer{o}, std::invalid_argument);
  o.sentences = {{"GGA", 1000.0, "IN"}};
  EXPECT_THROW(NmeaComposer{o}, std::invalid_argument);
  o.sentences = {{"GGA", 1.0, "I"}};
  EXPECT_THROW(NmeaComposer{o}, std::invalid_argument);
  o.sentences = {{"GGA", 1.0, "in"}};
  try {
    NmeaComposer c{o};
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("bridge"), std::string::npos) << e.what();
  }
  o.sentences = {{"GGA", 1.0, "IN"}};
  o.max_horizontal_sigma_m = -1;
  EXPECT_THROW(NmeaComposer{o}, std::invalid_argument);
}

TEST(OutputComposer, ReferencePointLeverArmByHand) {
  // Heading 90 deg (body x = east, body y = south), level; yaw rate 0.1 rad/s (turning to
  // starboard); reference point 10 m forward, 2 m to starboard, 1 m down of the IMU.
  nav::Solution sol = snapshot(NavMode::navigating).solution;
  sol.rpy_rad = nav::Vec3(0, 0, 90 * kDeg);
  sol.angular_rate_b_radps = nav::Vec3(0, 0, 0.1);
  sol.velocity_n_mps = nav::Vec3(0.0, 2.0, 0.0);
  sol.sigma_attitude_rad = nav::Vec3(0.001, 0.002, 0.01);
  const nav::Vec3 lever(10.0, 2.0, 1.0);
  const ReferenceSolution r = reference_solution(sol, lever);
  // C_n_b l = (-2, 10, 1) NED.
  const nav::Vec3 d = nav::Earth::wgs84().ned_from_geodetic(sol.position, r.position);
  // Earth::displace is first order in |l| / R: 1e-4 m covers |l|^2 / R for 10 m.
  EXPECT_NEAR(d.x(), -2.0, 1e-4);
  EXPECT_NEAR(d.y(), 10.0, 1e-4);
  EXPECT_NEAR(d.z(), 1.0, 1e-4);
  // w x l = (0,0,0.1) x (10,2,1) = (-0.2, 1.0, 0) body -> NED (-1.0, -0.2, 0).
  EXPECT_NEAR(r.velocity_n_mps.x(), -1.0, 1e-12);
  EXPECT_NEAR(r.velocity_n_mps.y(), 2.0 - 0.2, 1e-12);
  EXPECT_NEAR(r.velocity_n_mps.z(), 0.0, 1e-12);
  // psi x r with r = (-2, 10, 1), sigmas (0.001, 0.002, 0.01):
  //   N: sE^2 rD^2 + sD^2 rE^2 = 4e-6 + 1e-2;  E: sD^2 rN^2 + sN^2 rD^2 = 4e-4 + 1e-6;
  //   D: sN^2 rE^2 + sE^2 rN^2 = 1e-4 + 1.6e-5.
  const nav::Vec3& s0 = sol.sigma_position_ned_m;
  EXPECT_NEAR(r.sigma_position_ned_m.x(), std::sqrt(s0.x() * s0.x() + 4e-6 + 1e-2), 1e-12);
  EXPECT_NEAR(r.sigma_position_ned_m.y(), std::sqrt(s0.y() * s0.y() + 4e-4 + 1e-6), 1e-12);
  EXPECT_NEAR(r.sigma_position_ned_m.z(), std::sqrt(s0.z() * s0.z() + 1e-4 + 1.6e-5), 1e-12);
  // Bounded by sigma_att x |l| per axis.
  const double bound = sol.sigma_attitude_rad.norm() * lever.norm();
  for (int i = 0; i < 3; ++i)
    EXPECT_LE(r.sigma_position_ned_m[i], std::hypot(s0[i], bound) + 1e-12);

  // Through the composer: the reported position and course are the reference point's.
  NmeaOutputOptions o = all_sentences_1hz();
  o.reference_lever_b_m = {10.0, 2.0, 1.0};
  NmeaComposer c(o);
  NavSnapshot snap = snapshot(NavMode::navigating);
  snap.solution = sol;
  NmeaBatch b;
  prime(c, snap, kUtc0Ns);
  c.compose(snap, kUtc0Ns, sol.t.ns, b);
  const auto m = by_type(parse(b));
  const auto& gga = std::get<nmea::Gga>(m.at("GGA").msg);
  const nav::Geodetic got{gga.position->lat_deg * kDeg, gga.position->lon_deg * kDeg, *gga.alt_msl_m};
  const nav::Vec3 dg = nav::Earth::wgs84().ned_from_geodetic(sol.position, got);
  // Text resolution: 1e-5 minute of arc = 1.9 cm; altitude 0.01 m.
  EXPECT_NEAR(dg.x(), -2.0, 0.02);
  EXPECT_NEAR(dg.y(), 10.0, 0.02);
  EXPECT_NEAR(dg.z(), 1.0, 0.006);
  const auto& rmc = std::get<nmea::Rmc>(m.at("RMC").msg);
  EXPECT_NEAR(*rmc.speed_mps, std::hypot(1.0, 1.8), 0.005 * nmea::kKnotToMps);
  EXPECT_NEAR(*rmc.course_deg, std::atan2(1.8, -1.0) / kDeg, 0.005);
}

TEST(OutputComposer, ExtremeValuesStayWithin82BytesOrAreRefused) {
  auto edit = [](NavSnapshot& s) {
    s.solution.position = {-89.999999 * kDeg, -179.999999 * kDeg, -11999.0};
    s.solution.velocity_n_mps = nav::Vec3(-300.0, -300.0, 10.0);
    s.solution.rpy_rad = nav::Vec3(-89.99 * kDeg, -89.99 * kDeg, -0.0000001);
    s.solution.sigma_position_ned_m = nav::Vec3(700, 700, 99998);
    s.solution.sigma_attitude_rad = nav::Vec3(1.0, 1.0, 1.5);  // > 57 deg: still < 99
  };
  auto m = compose_once(NavMode::dead_reckoning, all_sentences_1hz(), kUtc0Ns + 86'399'999'000'000LL, edit);
  EXPECT_EQ(m.size(), 8u);  // parse() checked the length, checksum and decoding of each
  // A roll beyond PRDID's +-90 is refused, counted, never clamped.
  NmeaComposer c(all_sentences_1hz());
  NavSnapshot s = snapshot(NavMode::navigating);
  s.solution.rpy_rad.x() = 120 * kDeg;
  prime(c, s, kUtc0Ns);
  NmeaBatch b;
  c.compose(s, kUtc0Ns, s.solution.t.ns, b);
  EXPECT_EQ(b.refused, 1u);
  EXPECT_FALSE(by_type(parse(b)).count("PRDID"));
}

TEST(OutputPrdid, LayoutAndChecksum) {
  const auto e = encode_prdid(Prdid{-1.234, 0.005, 359.996});
  ASSERT_TRUE(e.ok());
  const std::string_view t = e.text();
  const std::string body = "PRDID,-1.23,0.01,0.00";
  char cs[3];
  std::snprintf(cs, sizeof cs, "%02X", nmea::checksum(body));
  EXPECT_EQ(t, "$" + body + "*" + cs + "\r\n");
  EXPECT_FALSE(encode_prdid(Prdid{91, 0, 0}).ok());
  EXPECT_FALSE(encode_prdid(Prdid{0, std::nan(""), 0}).ok());
  EXPECT_FALSE(encode_prdid(Prdid{0, 0, -1}).ok());
  EXPECT_EQ(encode_prdid(Prdid{-0.001, -90, 0}).text().substr(0, 20), "$PRDID,0.00,-90.00,0");
}

}  // namespace
