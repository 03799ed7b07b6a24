// navdecode adapter: --protocol nmea (NMEA 0183, drivers/nmea).
#include "drivers/nmea/parser.hpp"
#include "drivers/tools/decoders.hpp"
#include "drivers/tools/json_nmea.hpp"

namespace drivers::tools {
namespace {

std::unique_ptr<Decoder> make(const DecodeOptions&) { return make_parser_decoder<nmea::NmeaParser>(&nmea_to_json); }

}  // namespace
}  // namespace drivers::tools

NAVD_REGISTER_DECODER("nmea", "NMEA 0183: GGA RMC GST ZDA VTG HDT DBT DPT PASHR", &drivers::tools::make)
