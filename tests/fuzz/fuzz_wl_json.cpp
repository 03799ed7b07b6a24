// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: Water Linked DVL TCP JSON parser.
#include "drivers/dvl/wl_json.hpp"
#include "fuzz_split_check.hpp"
#include "../drivers/wl_json_same.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using drivers::dvl::WlJsonParser;
  fuzz::check_split_invariance<WlJsonParser>(data, size, [](const WlJsonParser& p) {
    if (const auto* v = std::get_if<drivers::dvl::WlVelocity>(&p.message()))
      for (double x : v->velocity_mps)
        if (!(x >= -drivers::dvl::kMaxDvlSpeedMps && x <= drivers::dvl::kMaxDvlSpeedMps)) std::abort();
    return std::to_string(p.message().index());
  });
  // The fixed-key scanner and nlohmann-json alone decode every line alike.
  if (!wl_test::decoders_agree(std::string_view(reinterpret_cast<const char*>(data), size))) std::abort();
  return 0;
}
