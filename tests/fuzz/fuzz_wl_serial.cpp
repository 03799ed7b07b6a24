// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: Water Linked DVL serial (wrz, CRC-8) parser.
#include "drivers/dvl/wl_serial.hpp"
#include "fuzz_split_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using drivers::dvl::WlSerialParser;
  fuzz::check_split_invariance<WlSerialParser>(data, size, [](const WlSerialParser& p) {
    return std::to_string(p.message().index());
  });
  return 0;
}
