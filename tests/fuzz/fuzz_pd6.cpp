// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: Teledyne RDI PD6 parser.
#include "drivers/dvl/pd6.hpp"
#include "fuzz_split_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using drivers::dvl::Pd6Parser;
  fuzz::check_split_invariance<Pd6Parser>(data, size, [](const Pd6Parser& p) {
    if (const auto* v = std::get_if<drivers::dvl::Pd6Velocity>(&p.message())) {
      (void)drivers::dvl::ship_to_body_frd(*v);
      (void)drivers::dvl::earth_to_ned(*v);
    }
    return std::to_string(p.message().index());
  });
  return 0;
}
