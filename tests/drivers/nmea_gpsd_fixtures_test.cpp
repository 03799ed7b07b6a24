// SPDX-License-Identifier: Apache-2.0
// Regression over gpsd's real NMEA captures (shared/data/gpsd-nmea): every
// .log is fed through NmeaParser in odd chunk sizes (or split at the
// capture's Delay-Cookie write boundaries), and for every sentence we decode
// that gpsd reported on, the values gpsd printed must match ours to the last
// digit gpsd prints: lat/lon (9 decimals), altMSL (4), speed (3), track (4),
// time (ms), GST sigmas (3), HDT heading (ATT, 3). Sentences with a wrong
// checksum (which gpsd drops: they never appear in the .chk echo) must be
// rejected by us too.
//
// Ties: where the exact value sits half-way between two printable values,
// gpsd's double arithmetic picks either neighbour (nmea-fuzzy-cases.log is
// made of such cases); we accept either neighbour there and nowhere else.
//
// Known, documented difference: gpsd applies a GPS week-rollover correction
// to old two-digit RMC dates (tcp-torture.log's 2007-12-23 is reported as
// 2027-08-08 = +1024 weeks). We report the date the receiver sent; the test
// accepts a difference of exactly 1024 weeks and counts those cases.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "drivers/nmea/parser.hpp"

namespace fs = std::filesystem;
using namespace drivers;
using namespace drivers::nmea;

namespace {

#ifndef NAVD_GPSD_NMEA_DIR
#error "NAVD_GPSD_NMEA_DIR must be defined by the build"
#endif

std::string read_file(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::vector<std::string> split_lines(const std::string& s) {
  std::vector<std::string> out;
  std::size_t b = 0;
  while (b < s.size()) {
    std::size_t e = s.find('\n', b);
    if (e == std::string::npos) e = s.size();
    std::string l = s.substr(b, e - b);
    while (!l.empty() && l.back() == '\r') l.pop_back();
    out.push_back(l);
    b = e + 1;
  }
  return out;
}

std::string fmt(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string tod_string(const TimeOfDay& t) {
  char buf[32];
  const long long ms = (t.ns + 500'000) / 1'000'000;  // gpsd prints milliseconds
  std::snprintf(buf, sizeof buf, "%02lld:%02lld:%02lld.%03lld", ms / 3'600'000, ms / 60'000 % 60,
                ms / 1000 % 60, ms % 1000);
  return buf;
}

long days_from_civil(int y, int m, int d) {  // H. Hinnant's algorithm (public domain)
  y -= m <= 2;
  const long era = (y >= 0 ? y : y - 399) / 400;
  const long yoe = y - era * 400;
  const long doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const long doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + doe - 719468;
}

/// One sentence echoed in a .chk file and the JSON reports that followed it.
struct Echo {
  std::string sentence;
  std::vector<nlohmann::json> reports;
};

std::vector<Echo> read_chk(const fs::path& p) {
  std::vector<Echo> out;
  for (const auto& l : split_lines(read_file(p))) {
    if (l.empty() || l[0] == '#') continue;
    if (l[0] == '{') {
      if (!out.empty()) out.back().reports.push_back(nlohmann::json::parse(l, nullptr, false));
    } else {
      out.push_back({l, {}});
    }
  }
  return out;
}

const nlohmann::json* find_report(const Echo& e, std::string_view cls) {
  for (const auto& j : e.reports)
    if (j.is_object() && j.value("class", "") == cls) return &j;
  return nullptr;
}

struct Stats {
  int files = 0, ties = 0, corrupted_lines = 0, decoded = 0, matched = 0, compared_fields = 0, rollover_dates = 0;
  int bad_checksum_lines = 0;
};

class Checker {
 public:
  Checker(std::string file, Stats& st) : file_(std::move(file)), st_(st) {}

  void expect_num(const nlohmann::json& j, const char* key, std::optional<double> ours,
                  int decimals, const std::string& sentence) {
    if (!ours || !j.contains(key)) return;
    ++st_.compared_fields;
    const double theirs = j[key].get<double>();
    if (fmt(theirs, decimals) == fmt(*ours, decimals)) return;
    // A tie: the exact decimal value the receiver sent lies half-way between
    // two printable values (e.g. 4134.49822493' = 41.5749704155 deg exactly);
    // gpsd's lossy double path picks either neighbour. Both are correct
    // roundings; accept exactly that case and count it.
    const double half = 0.5 * std::pow(10.0, -decimals);
    const double d = std::fabs(theirs - *ours);
    if (std::fabs(d - half) < 1e-4 * half) { ++st_.ties; return; }
    ADD_FAILURE() << file_ << ": " << key << " of " << sentence << ": gpsd "
                  << fmt(theirs, decimals) << " ours " << fmt(*ours, decimals);
  }

  void expect_time(const nlohmann::json& j, const std::optional<TimeOfDay>& tod,
                   const std::optional<Date>& date, const std::string& sentence) {
    if (!tod || !j.contains("time")) return;
    const std::string t = j["time"].get<std::string>();  // YYYY-MM-DDTHH:MM:SS.sssZ
    ASSERT_EQ(t.size(), 24u) << t;
    ++st_.compared_fields;
    EXPECT_EQ(t.substr(11, 12), tod_string(*tod)) << file_ << ": time of " << sentence;
    if (!date) return;
    const long theirs = days_from_civil(std::stoi(t.substr(0, 4)), std::stoi(t.substr(5, 2)),
                                        std::stoi(t.substr(8, 2)));
    const long ours = days_from_civil(date->year, date->month, date->day);
    if (theirs - ours == 1024L * 7) { ++st_.rollover_dates; return; }
    EXPECT_EQ(theirs, ours) << file_ << ": date of " << sentence << " gpsd " << t;
  }

  void check(const Message& m, const Echo& e) {
    const std::string& s = e.sentence;
    const nlohmann::json* tpv = find_report(e, "TPV");
    if (const auto* g = std::get_if<Gga>(&m); g && tpv) {
      if (g->fix_quality != 0 && g->position && tpv->contains("lat")) {
        expect_num(*tpv, "lat", g->position->lat_deg, 9, s);
        expect_num(*tpv, "lon", g->position->lon_deg, 9, s);
        expect_num(*tpv, "altMSL", g->alt_msl_m, 4, s);
      }
      expect_time(*tpv, g->utc, std::nullopt, s);
    } else if (const auto* r = std::get_if<Rmc>(&m); r && tpv) {
      if (r->valid && r->position && tpv->contains("lat")) {
        expect_num(*tpv, "lat", r->position->lat_deg, 9, s);
        expect_num(*tpv, "lon", r->position->lon_deg, 9, s);
        expect_num(*tpv, "speed", r->speed_mps, 3, s);
        expect_num(*tpv, "track", r->course_deg, 4, s);
        expect_time(*tpv, r->utc, r->date, s);  // gpsd ignores the time of a 'V' RMC
      }
    } else if (const auto* z = std::get_if<Zda>(&m); z && tpv) {
      expect_time(*tpv, z->utc, z->date, s);
    } else if (const auto* v = std::get_if<Vtg>(&m); v && tpv) {
      expect_num(*tpv, "speed", v->speed_mps, 3, s);
      expect_num(*tpv, "track", v->course_true_deg, 4, s);
    } else if (const auto* gs = std::get_if<Gst>(&m)) {
      if (const auto* j = find_report(e, "GST")) {
        expect_num(*j, "rms", gs->rms_m, 3, s);
        expect_num(*j, "lat", gs->sigma_lat_m, 3, s);
        expect_num(*j, "lon", gs->sigma_lon_m, 3, s);
        expect_num(*j, "alt", gs->sigma_alt_m, 3, s);
        expect_num(*j, "major", gs->sigma_major_m, 3, s);
        expect_num(*j, "minor", gs->sigma_minor_m, 3, s);
        expect_time(*j, gs->utc, std::nullopt, s);
      }
    } else if (const auto* h = std::get_if<Hdt>(&m)) {
      if (const auto* j = find_report(e, "ATT")) expect_num(*j, "heading", h->heading_deg, 3, s);
    }
  }

 private:
  std::string file_;
  Stats& st_;
};

bool checksum_ok(const std::string& l) {
  const auto star = l.rfind('*');
  if (l.empty() || l[0] != '$' || star == std::string::npos || l.size() != star + 3) return true;
  return checksum(std::string_view(l).substr(1, star - 1)) ==
         std::stoul(l.substr(star + 1), nullptr, 16);
}

void run_capture(const fs::path& log, Stats& st) {
  SCOPED_TRACE(log.filename().string());
  // Raw lines exactly as captured (line endings kept, CR CR LF included).
  const std::string raw = read_file(log);
  std::vector<std::string> lines;
  for (std::size_t b = 0; b < raw.size();) {
    std::size_t e = raw.find('\n', b);
    e = e == std::string::npos ? raw.size() : e + 1;
    lines.push_back(raw.substr(b, e - b));
    b = e;
  }
  char cookie = '\0';
  std::string data;
  for (const auto& l : lines) {
    if (!l.empty() && l[0] == '#') {
      if (l.rfind("# Delay-Cookie:", 0) == 0) {
        const auto p = l.find_first_not_of(' ', 15);
        if (p != std::string::npos) cookie = l[p];
      }
      continue;
    }
    data += l;
  }
  // Chunks: at the cookie's write boundaries, else a fixed 1..13 byte cycle.
  std::vector<std::string> chunks;
  if (cookie != '\0') {
    std::string cur;
    for (char c : data) {
      if (c == cookie) { chunks.push_back(cur); cur.clear(); }
      else cur += c;
    }
    chunks.push_back(cur);
  } else {
    std::size_t at = 0, n = 1;
    while (at < data.size()) {
      chunks.push_back(data.substr(at, n));
      at += n;
      n = n % 13 + 1;
    }
  }
  std::string stripped;
  for (const auto& c : chunks) stripped += c;

  const std::vector<Echo> echo = read_chk(fs::path(log.string() + ".chk"));
  std::size_t next_echo = 0;
  Checker checker(log.filename().string(), st);
  std::vector<std::string> ours;
  NmeaParser parser;
  std::int64_t t = 0;
  for (const auto& c : chunks) {
    const RxChunk chunk{{reinterpret_cast<const std::uint8_t*>(c.data()), c.size()}, ++t};
    parser.feed(chunk, [&](const Message& m, const Sentence& s) {
      ++st.decoded;
      ours.emplace_back(s.raw);
      EXPECT_EQ(std::visit([](const auto& x) { return x.t_rx_ns; }, m), t);
      // Match against gpsd's echo, in stream order.
      std::size_t k = next_echo;
      while (k < echo.size() && echo[k].sentence != s.raw) ++k;
      ASSERT_LT(k, echo.size()) << "we decoded a sentence gpsd never echoed: " << s.raw;
      next_echo = k + 1;
      ++st.matched;
      checker.check(m, echo[k]);
    });
  }
  parser.finish();

  // Wrong checksums: gpsd drops them (not echoed); so must we.
  std::size_t bad = 0;
  for (const auto& l : split_lines(stripped)) {
    if (checksum_ok(l)) continue;
    if (l.find('$', 1) != std::string::npos) {  // a collision: framed as garbage + sentence
      for (const auto& o : ours) EXPECT_NE(o, l);
      continue;
    }
    ++bad;
    for (const auto& e : echo) ASSERT_NE(e.sentence, l) << "gpsd accepted a bad checksum?";
    for (const auto& o : ours) EXPECT_NE(o, l) << "we accepted a bad checksum: " << l;
  }
  st.bad_checksum_lines += static_cast<int>(bad);
  EXPECT_GE(parser.counters().count(RejectReason::bad_checksum), bad);

  // Every sentence of a type we decode that gpsd accepted, we accept too.
  std::size_t k = 0;
  for (const auto& e : echo) {
    const std::string& l = e.sentence;
    if (l.size() < 7 || l[0] != '$') continue;
    const std::string f = l.substr(3, 3);
    if (f != "GGA" && f != "RMC" && f != "GST" && f != "ZDA" && f != "VTG" && f != "HDT" &&
        f != "DBT" && f != "DPT")
      continue;
    while (k < ours.size() && ours[k] != l) ++k;
    EXPECT_LT(k, ours.size()) << "gpsd accepted, we rejected: " << l;
    if (k == ours.size()) k = 0;
  }

  // Corrupted checksums: change one digit of every line that checks, the
  // way a noisy link would; gpsd drops such a sentence and so must we.
  std::string corrupted;
  std::size_t n_corrupt = 0;
  for (auto l : split_lines(stripped)) {
    if (l.empty() || l[0] != '$' || !checksum_ok(l) || l.find('*') == std::string::npos) continue;
    const auto p = l.find_first_of("0123456789", 1);
    if (p == std::string::npos || p >= l.find('*')) continue;
    l[p] = static_cast<char>('0' + (l[p] - '0' + 1) % 10);
    corrupted += l + "\r\n";
    ++n_corrupt;
  }
  NmeaParser p2;
  int accepted = 0;
  p2.feed({{reinterpret_cast<const std::uint8_t*>(corrupted.data()), corrupted.size()}, 0},
          [&](const Message&, const Sentence&) { ++accepted; });
  EXPECT_EQ(accepted, 0);
  EXPECT_EQ(p2.counters().count(RejectReason::bad_checksum), n_corrupt);
  st.corrupted_lines += static_cast<int>(n_corrupt);
}

TEST(GpsdCaptures, EveryCaptureMatchesGpsd) {
  const fs::path dir = NAVD_GPSD_NMEA_DIR;
  ASSERT_TRUE(fs::is_directory(dir))
      << "gpsd NMEA fixtures not found at " << dir
      << " (expected shared/data/gpsd-nmea beside the repository checkout)";
  std::vector<fs::path> logs;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".log" && fs::exists(e.path().string() + ".chk"))
      logs.push_back(e.path());
  std::sort(logs.begin(), logs.end());
  ASSERT_GE(logs.size(), 20u) << "too few captures in " << dir;
  Stats st;
  for (const auto& l : logs) {
    ++st.files;
    run_capture(l, st);
  }
  std::printf("[ gpsd ] files=%d decoded=%d matched=%d fields_compared=%d "
              "rollover_dates=%d bad_checksum_lines=%d ties=%d corrupted_rejected=%d\n",
              st.files, st.decoded, st.matched, st.compared_fields, st.rollover_dates,
              st.bad_checksum_lines, st.ties, st.corrupted_lines);
  EXPECT_GT(st.compared_fields, 2500);
  EXPECT_GT(st.corrupted_lines, 3500);
}

}  // namespace
