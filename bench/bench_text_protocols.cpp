// SPDX-License-Identifier: Apache-2.0
// Throughput of the text-protocol parsers (MB/s via bytes_per_second, and
// ns per decoded message via the "ns_per_msg" counter). Target: >= 100 MB/s
// each. Inputs are realistic streams built in memory (no file I/O timed).
// Note: Google Benchmark prints the inverted-rate counter with an "s"
// suffix; the number of "ns_per_msg" is nanoseconds per message.
#include <benchmark/benchmark.h>

#include <string>

#include "drivers/depth/keller.hpp"
#include "drivers/depth/prvat.hpp"
#include "drivers/dvl/pd6.hpp"
#include "drivers/dvl/wl_json.hpp"
#include "drivers/dvl/wl_serial.hpp"
#include "drivers/nmea/encoder.hpp"
#include "drivers/nmea/parser.hpp"

namespace {

constexpr std::size_t kStreamBytes = 1 << 20;  // ~1 MiB per iteration

std::string repeat_to_size(const std::string& block) {
  std::string s;
  while (s.size() < kStreamBytes) s += block;
  return s;
}

std::string nmea_stream() {
  using namespace drivers::nmea;
  std::string block;
  for (int k = 0; k < 10; ++k) {
    const TimeOfDay t{(36000LL + k) * 1'000'000'000LL};
    Gga g;
    g.talker = TalkerId::from("GP");
    g.utc = t;
    g.position = LatLon{41.574970205 + k * 1e-6, -93.750558641};
    g.fix_quality = 2;
    g.satellites = 9;
    g.hdop = 1.0;
    g.alt_msl_m = 278.02;
    g.geoid_sep_m = -31.44;
    Rmc r;
    r.talker = g.talker;
    r.utc = t;
    r.valid = true;
    r.position = g.position;
    r.speed_mps = 1.67;
    r.course_deg = 92.3;
    r.date = Date{2020, 3, 18};
    r.mode = 'D';
    Gst s;
    s.utc = t;
    s.rms_m = 0.5;
    s.sigma_lat_m = s.sigma_lon_m = 1.2;
    s.sigma_alt_m = 2.0;
    Hdt h;
    h.heading_deg = 274.07;
    Vtg v;
    v.course_true_deg = 92.3;
    v.speed_mps = 1.67;
    block += std::string(encode(g).text()) + std::string(encode(r).text()) + std::string(encode(s).text()) +
             std::string(encode(h).text()) + std::string(encode(v).text()) +
             "$GPGSV,3,1,12,28,14,150,41,09,15,254,41,10,43,192,47,13,06,081,36*7A\r\n";
  }
  return repeat_to_size(block);
}

std::string wl_json_stream() {
  drivers::dvl::WlVelocity v;
  v.velocity_mps = {0.512, -0.031, 0.004};
  v.velocity_valid = true;
  v.fom_mps = 0.0016;
  v.has_covariance = true;
  v.covariance_m2ps2 = {2.4e-08, -3.3e-09, -1.6e-09, -3.3e-09, 1.4e-08, 4.0e-10, -1.6e-09, 4.0e-10, 1.5e-09};
  v.altitude_m = 12.5;
  v.time_since_last_ms = 106.39;
  v.time_of_validity_us = 1638191471563017;
  v.time_of_transmission_us = 1638191471752336;
  v.tracking_mode = drivers::dvl::TrackingMode::bottom;
  v.transducer_count = 4;
  for (int i = 0; i < 4; ++i) v.transducers[static_cast<std::size_t>(i)] = {i, 0.1, 14.2, -30.5, -88.7, true};
  return repeat_to_size(drivers::dvl::encode_wl_velocity(v) +
                        R"({"ts":49056.809,"x":12.43,"y":64.61,"z":1.76,"std":0.0019,"roll":0.61,"pitch":0.61,"yaw":0.61,"type":"position_local","status":0,"format":"json_v3.1"})"
                        "\n");
}

std::string wl_serial_stream() {
  drivers::dvl::WlVelocity v;
  v.velocity_mps = {0.512, -0.031, 0.004};
  v.velocity_valid = true;
  v.altitude_m = 12.5;
  v.covariance_m2ps2 = {1e-4, 0, 0, 0, 1e-4, 0, 0, 0, 1e-4};
  v.time_of_validity_us = 1638191471563017;
  v.time_of_transmission_us = 1638191471752336;
  return repeat_to_size(drivers::dvl::encode_wl_serial_velocity(v) +
                        drivers::dvl::wl_serial_frame("wru,0,0.070,1.10,-40,-95"));
}

std::string pd6_stream() {
  return repeat_to_size(
      ":SA, +0.00, +0.00,  0.00\r\n:TS,22020812061800, 0.0, +0.0,   0.0,1475.0,  0\r\n"
      ":WI,    +0,    +0,    +0,    +0,V\r\n:WS,    +0,    +0,    +0,V\r\n:WE,    +0,    +0,    +0,V\r\n"
      ":WD,       +0.00,       +0.00,       +0.00,   0.00,  0.00\r\n:BI,  +123,  -420, +2000,    +0,A\r\n"
      ":BS,  -420,  +123, +2000,A\r\n:BE,    +0,    +0,    +0,V\r\n"
      ":BD,       +0.00,       +0.00,       +0.00,   5.32,  0.00\r\n");
}

std::string prvat_stream() {
  drivers::depth::Prvat m;
  m.altitude_m = 12.34;
  m.pressure_pa = 201843.0;
  return repeat_to_size(drivers::depth::encode_prvat(m));
}

std::string keller_stream() {
  const auto f = drivers::depth::encode_keller_f73_reply(1, 2.01843f, 0);
  return repeat_to_size(std::string(f.begin(), f.end()));
}

template <class Parser>
void run_parser(benchmark::State& state, const std::string& text) {
  const std::span<const std::uint8_t> bytes(reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
  const std::size_t chunk = static_cast<std::size_t>(state.range(0));
  std::uint64_t msgs = 0;
  for (auto _ : state) {
    Parser p;
    for (std::size_t at = 0; at < bytes.size(); at += chunk) {
      auto in = bytes.subspan(at, std::min(chunk, bytes.size() - at));
      while (!in.empty()) {
        const auto r = p.step(in, static_cast<std::int64_t>(at));
        in = in.subspan(r.consumed);
        if (r.status == drivers::FrameStatus::good) {
          ++msgs;
          benchmark::DoNotOptimize(p.message());
        }
      }
    }
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes.size()));
  state.counters["msgs"] = benchmark::Counter(static_cast<double>(msgs), benchmark::Counter::kAvgIterations);
  state.counters["ns_per_msg"] = benchmark::Counter(static_cast<double>(msgs) * 1e-9,
                                                    benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_Nmea(benchmark::State& s) { static const auto t = nmea_stream(); run_parser<drivers::nmea::NmeaParser>(s, t); }
void BM_WlJson(benchmark::State& s) { static const auto t = wl_json_stream(); run_parser<drivers::dvl::WlJsonParser>(s, t); }
void BM_WlSerial(benchmark::State& s) { static const auto t = wl_serial_stream(); run_parser<drivers::dvl::WlSerialParser>(s, t); }
void BM_Pd6(benchmark::State& s) { static const auto t = pd6_stream(); run_parser<drivers::dvl::Pd6Parser>(s, t); }
void BM_DepthPrvat(benchmark::State& s) { static const auto t = prvat_stream(); run_parser<drivers::depth::DepthParser>(s, t); }

void BM_DepthKeller(benchmark::State& s) { static const auto t = keller_stream(); run_parser<drivers::depth::KellerParser>(s, t); }

void BM_NmeaEncodeGga(benchmark::State& state) {
  drivers::nmea::Gga g;
  g.utc = drivers::nmea::TimeOfDay{36000LL * 1'000'000'000LL};
  g.position = drivers::nmea::LatLon{59.9999999, -10.5};
  g.fix_quality = 6;
  g.hdop = 1.0;
  g.alt_msl_m = -120.5;
  for (auto _ : state) {
    auto e = drivers::nmea::encode(g);
    benchmark::DoNotOptimize(e);
  }
}

}  // namespace

// Arg = read size in bytes (4096: a typical read; 64: small serial reads).
BENCHMARK(BM_Nmea)->Arg(4096)->Arg(64);
BENCHMARK(BM_WlJson)->Arg(4096)->Arg(64);
BENCHMARK(BM_WlSerial)->Arg(4096)->Arg(64);
BENCHMARK(BM_Pd6)->Arg(4096)->Arg(64);
BENCHMARK(BM_DepthPrvat)->Arg(4096)->Arg(64);
BENCHMARK(BM_DepthKeller)->Arg(4096)->Arg(64);
BENCHMARK(BM_NmeaEncodeGga);
BENCHMARK_MAIN();
