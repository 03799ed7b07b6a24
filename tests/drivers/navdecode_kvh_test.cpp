// SPDX-License-Identifier: Apache-2.0
// navdecode --protocol kvh1750: the JSON key contract, stats, exit status 0 on
// garbage, for formats A, B and C and split reads.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "kvh_test_util.hpp"

#ifndef NAVDECODE_BIN
#error "NAVDECODE_BIN must be defined"
#endif

using namespace drivers;
using namespace drivers::kvh;

namespace {

struct RunResult {
  int status = -1;
  std::vector<nlohmann::json> lines;
};

RunResult navdecode(const std::string& args) {
  RunResult r;
  FILE* p = ::popen((std::string("'") + NAVDECODE_BIN + "' " + args + " 2>/dev/null").c_str(), "r");
  if (!p) return r;
  std::string out;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
  const int st = ::pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  for (std::size_t b = 0; b < out.size();) {
    std::size_t e = out.find('\n', b);
    if (e == std::string::npos) e = out.size();
    r.lines.push_back(nlohmann::json::parse(out.substr(b, e - b), nullptr, false));
    b = e + 1;
  }
  return r;
}

std::string write_temp(const std::vector<std::uint8_t>& bytes) {
  char path[] = "/tmp/navdecode_kvh_XXXXXX";
  const int fd = ::mkstemp(path);
  if (fd >= 0) {
    [[maybe_unused]] const auto w = ::write(fd, bytes.data(), bytes.size());
    ::close(fd);
  }
  return path;
}

class NavdecodeKvh : public ::testing::TestWithParam<KvhFormat> {};

}  // namespace

TEST_P(NavdecodeKvh, KeysAndStats) {
  const KvhFormat f = GetParam();
  std::vector<std::uint8_t> s{0x00, 0x11, 0xFE};  // garbage
  std::uint8_t bit[16];
  kvh_test::append(s, std::span(bit, kvh_encode_bit(KvhBitKind::aa, {}, bit)));
  for (std::uint8_t q : {1, 2, 5}) kvh_test::append(s, kvh_test::encode(kvh_test::make_raw(f, q)));
  auto bad = kvh_test::encode(kvh_test::make_raw(f, 6));
  bad[10] ^= 0x40;  // CRC failure
  kvh_test::append(s, bad);
  const std::string path = write_temp(s);
  const char fmt = "ABC"[static_cast<int>(f)];
  const RunResult r = navdecode(std::string("--protocol kvh1750 --format ") + fmt + " --chunk 3 " + path);
  ::unlink(path.c_str());
  ASSERT_EQ(r.status, 0);
  ASSERT_EQ(r.lines.size(), 5u);  // BIT, 3 samples, stats
  EXPECT_EQ(r.lines[0]["type"], "imu_bit");
  for (int i = 1; i <= 3; ++i) {
    const auto& j = r.lines[i];
    EXPECT_EQ(j["type"], "imu");
    for (const char* key : {"seq", "status", "gyro", "accel"}) EXPECT_TRUE(j.contains(key)) << key;
    EXPECT_EQ(j["gyro"].size(), 3u);
    EXPECT_EQ(j["accel"].size(), 3u);
    EXPECT_EQ(j["status"], 0x77);
  }
  EXPECT_EQ(r.lines[3]["seq"], 5);
  EXPECT_EQ(r.lines[3]["lost_before"], 2);
  const auto& st = r.lines[4]["stats"];
  EXPECT_EQ(st["good"], 3);
  EXPECT_EQ(st["bad_checksum"], 1);
  EXPECT_EQ(st["lost_samples"], 2);
  EXPECT_EQ(st["bit_messages"], 1);
  EXPECT_EQ(st["samples"], 3);
  EXPECT_EQ(st["unsupported"], 1);  // the BIT message: reported, not data
  EXPECT_EQ(st["bytes_in"], s.size());
}

INSTANTIATE_TEST_SUITE_P(Formats, NavdecodeKvh, ::testing::Values(KvhFormat::A, KvhFormat::B, KvhFormat::C),
                         [](const auto& info) { return std::string(1, "ABC"[static_cast<int>(info.param)]); });

TEST(NavdecodeKvhGarbage, RandomBytesExitZero) {
  std::mt19937 rng(5);
  std::vector<std::uint8_t> s(20000);
  for (auto& b : s) b = static_cast<std::uint8_t>(rng());
  const std::string path = write_temp(s);
  const RunResult r = navdecode("--protocol kvh1750 " + path);
  ::unlink(path.c_str());
  ASSERT_EQ(r.status, 0);
  ASSERT_FALSE(r.lines.empty());
  EXPECT_TRUE(r.lines.back().contains("stats"));
}
