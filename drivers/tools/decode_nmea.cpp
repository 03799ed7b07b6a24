// SPDX-License-Identifier: Apache-2.0
// navdecode adapter: --protocol nmea (NMEA 0183, drivers/nmea).
#include "drivers/nmea/parser.hpp"
#include "drivers/tools/decoders.hpp"
#include "drivers/tools/json_nmea.hpp"

namespace drivers::tools {

std::unique_ptr<Decoder> make_nmea_decoder(const DecodeOptions&) {
  return make_parser_decoder<nmea::NmeaParser>(&nmea_to_json);
}

}  // namespace drivers::tools
