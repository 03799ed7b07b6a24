// SPDX-License-Identifier: Apache-2.0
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

}  // namespace

std::unique_ptr<Decoder> make_wl_json_decoder(const DecodeOptions&) {
  return make_parser_decoder<dvl::WlJsonParser>(&wl_json);
}
std::unique_ptr<Decoder> make_wl_serial_decoder(const DecodeOptions&) {
  return make_parser_decoder<dvl::WlSerialParser>(&wl_json);
}
std::unique_ptr<Decoder> make_pd6_decoder(const DecodeOptions&) {
  return make_parser_decoder<dvl::Pd6Parser>(&pd6_to_json);
}
}  // namespace drivers::tools
