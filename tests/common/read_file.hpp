// SPDX-License-Identifier: Apache-2.0
// A whole file as bytes in a string ("" when it cannot be read: the test's own assertion says why).
#pragma once
#include <fstream>
#include <iterator>
#include <string>

namespace test_support {

inline std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

}  // namespace test_support
