// navdecode adapters: --protocol wl-dvl (Water Linked TCP JSON),
// wl-dvl-serial (Water Linked serial wrz) and pd6 (Teledyne RDI PD6).
#include "drivers/dvl/pd6.hpp"
#include "drivers/dvl/wl_json.hpp"
#include "drivers/dvl/wl_serial.hpp"
#include "drivers/tools/decoders.hpp"
#include "drivers/tools/json_dvl.hpp"

namespace drivers::tools {
namespace {

nlohmann::json wl_json(const dvl::WlMessage& m, std::string_view) { return wl_to_json(m); }

std::unique_ptr<Decoder> make_wl(const DecodeOptions&) { return make_parser_decoder<dvl::WlJsonParser>(&wl_json); }
std::unique_ptr<Decoder> make_wl_serial(const DecodeOptions&) { return make_parser_decoder<dvl::WlSerialParser>(&wl_json); }
std::unique_ptr<Decoder> make_pd6(const DecodeOptions&) { return make_parser_decoder<dvl::Pd6Parser>(&pd6_to_json); }

}  // namespace
}  // namespace drivers::tools

NAVD_REGISTER_DECODER("wl-dvl", "Water Linked DVL-A50/A125 TCP JSON", &drivers::tools::make_wl)
NAVD_REGISTER_DECODER("wl-dvl-serial", "Water Linked DVL-A50/A125 serial (wrz, CRC-8)", &drivers::tools::make_wl_serial)
NAVD_REGISTER_DECODER("pd6", "Teledyne RDI PD6 (also Water Linked PD6 output)", &drivers::tools::make_pd6)
