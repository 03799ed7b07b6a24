// SPDX-License-Identifier: Apache-2.0
// Helpers for the recording and store tests: a private temp directory, file bytes.
#pragma once
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "../common/temp_dir.hpp"

namespace navd::record::test {

/// The common private directory (tests/common/temp_dir.hpp), seen as a std::filesystem::path:
/// these tests build their file names with path arithmetic.
class TempDir {
 public:
  std::filesystem::path path() const { return dir_.path(); }
  std::string str() const { return dir_.path(); }

 private:
  test_support::TempDir dir_{"navd-record"};
};

inline std::vector<std::uint8_t> read_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void write_bytes(const std::filesystem::path& p, const std::vector<std::uint8_t>& b) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}

}  // namespace navd::record::test
