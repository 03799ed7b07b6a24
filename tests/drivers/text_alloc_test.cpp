// SPDX-License-Identifier: Apache-2.0
// "Never allocates per message": counts heap allocations made while the
// parsers run over a stream (global operator new replaced in this binary
// only). NMEA, PD6, Water Linked serial, depth ($PRVAT) and Keller must make
// none after construction. Water Linked JSON is measured and reported: it
// uses nlohmann-json's SAX parser, whose lexer allocates its token buffer
// (documented deviation in drivers/dvl/wl_json.hpp).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <string>

#include "drivers/depth/keller.hpp"
#include "drivers/depth/prvat.hpp"
#include "drivers/dvl/pd6.hpp"
#include "drivers/dvl/wl_json.hpp"
#include "drivers/dvl/wl_serial.hpp"
#include "drivers/nmea/encoder.hpp"
#include "drivers/nmea/parser.hpp"

namespace {
std::atomic<long> g_allocs{0};
std::atomic<bool> g_counting{false};
}  // namespace

void* operator new(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocs.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {

template <class Parser, class... Args>
long allocations_while_parsing(const std::string& text, Args&&... args) {
  Parser p(std::forward<Args>(args)...);
  std::span<const std::uint8_t> in(reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
  long good = 0;
  g_allocs = 0;
  g_counting = true;
  while (!in.empty()) {
    const std::size_t n = std::min<std::size_t>(in.size(), 7);  // odd chunking
    auto chunk = in.first(n);
    while (!chunk.empty()) {
      const auto r = p.step(chunk, 1);
      chunk = chunk.subspan(r.consumed);
      if (r.status == drivers::FrameStatus::good) ++good;
    }
    in = in.subspan(n);
  }
  p.finish();
  g_counting = false;
  EXPECT_GT(good, 0);
  return g_allocs.load();
}

std::string times(const std::string& s, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += s;
  return out;
}

TEST(NoAllocation, Nmea) {
  drivers::nmea::Gga g;
  g.position = drivers::nmea::LatLon{41.5, -93.7};
  g.fix_quality = 1;
  g.alt_msl_m = 10;
  const std::string text = times(std::string(drivers::nmea::encode(g).text()) + "garbage\r\n$GPGGA,bad*00\r\n", 200);
  EXPECT_EQ(allocations_while_parsing<drivers::nmea::NmeaParser>(text), 0);
}

TEST(NoAllocation, Pd6) {
  EXPECT_EQ(allocations_while_parsing<drivers::dvl::Pd6Parser>(
                times(":BI,  +123,  -420, +2000,    +0,A\r\n:BS,-32768,  +123, +2000,V\r\nxx", 200)),
            0);
}

TEST(NoAllocation, WlSerial) {
  EXPECT_EQ(allocations_while_parsing<drivers::dvl::WlSerialParser>(times(
                "wrz,0.120,-0.400,2.000,y,1.30,1.855,1e-07;0;1.4;0;1.2;0;0.2;0;1e+09,7,14,123.00,1*50\r\n", 200)),
            0);
}

TEST(NoAllocation, DepthPrvatAndKeller) {
  drivers::depth::Prvat m;
  m.altitude_m = 1.0;
  m.pressure_pa = 2e5;
  EXPECT_EQ(allocations_while_parsing<drivers::depth::DepthParser>(times(drivers::depth::encode_prvat(m), 200)), 0);
  const auto f = drivers::depth::encode_keller_f73_reply(1, 1.5f, 0);
  EXPECT_EQ(allocations_while_parsing<drivers::depth::KellerParser>(times(std::string(f.begin(), f.end()), 200)), 0);
}

TEST(NoAllocation, WlJsonMeasured) {
  const std::string line =
      R"({"time":1.0,"vx":0.1,"vy":-0.2,"vz":0.03,"fom":0.002,"altitude":2.5,"velocity_valid":true,"status":0,"type":"velocity","time_of_validity":1638191471563017})"
      "\n";
  const long n = allocations_while_parsing<drivers::dvl::WlJsonParser>(times(line, 100));
  std::printf("[ alloc ] WL JSON: %.2f heap allocations per message (nlohmann lexer token buffer)\n", n / 100.0);
  EXPECT_LE(n, 100 * 16);  // bounded: a few per message, never growing with the stream
}

}  // namespace
