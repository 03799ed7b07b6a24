// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: NMEA 0183 parser (framing, splitter, decoders) and the
// encoder fed with whatever the decoder accepted.
#include <variant>

#include "drivers/nmea/encoder.hpp"
#include "drivers/nmea/parser.hpp"
#include "fuzz_split_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using drivers::nmea::NmeaParser;
  fuzz::check_split_invariance<NmeaParser>(data, size, [](const NmeaParser& p) {
    std::visit(
        [](const auto& m) {
          if constexpr (requires { drivers::nmea::encode(m); }) {
            const auto e = drivers::nmea::encode(m);
            if (e.ok() && (e.size > drivers::nmea::kMaxOutputLength || e.text().back() != '\n')) std::abort();
          }
        },
        p.message());
    return std::string(p.sentence().raw);
  });
  return 0;
}
