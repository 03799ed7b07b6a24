// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: Keller bus function 73 framer/parser.
#include "drivers/depth/keller.hpp"
#include "fuzz_split_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using drivers::depth::KellerParser;
  fuzz::check_split_invariance<KellerParser>(data, size, [](const KellerParser& p) {
    return std::to_string(p.message().index());
  });
  return 0;
}
