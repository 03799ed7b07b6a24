// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: depth port parser (Valeport $PRVAT + DBT/DPT).
#include "drivers/depth/prvat.hpp"
#include "fuzz_split_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using drivers::depth::DepthParser;
  fuzz::check_split_invariance<DepthParser>(data, size, [](const DepthParser& p) {
    return std::to_string(p.message().index());
  });
  return 0;
}
