// SPDX-License-Identifier: Apache-2.0
// navdecode adapter: --protocol depth-keller (Keller bus function 73 replies,
// channel P1 assumed, depth with the default DepthConfig).
#include "drivers/depth/keller.hpp"
#include "drivers/tools/decoders.hpp"

namespace drivers::tools {
namespace {

nlohmann::json opt(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }

struct Visitor {
  nlohmann::json operator()(const std::monostate&) const { return {{"type", "none"}}; }
  nlohmann::json operator()(const depth::KellerReading& k) const {
    return {{"type", "keller"}, {"address", k.address}, {"channel", static_cast<int>(k.channel)},
            {"value", k.value}, {"status", k.status}, {"pressure_pa", opt(k.pressure_pa)},
            {"depth_m", opt(k.depth_m)}};
  }
  nlohmann::json operator()(const depth::KellerException& e) const {
    return {{"type", "keller_exception"}, {"address", e.address}, {"code", e.code}};
  }
};

nlohmann::json to_json(const depth::KellerMessage& m) { return std::visit(Visitor{}, m); }

}  // namespace

std::unique_ptr<Decoder> make_keller_decoder(const DecodeOptions&) {
  return make_parser_decoder<depth::KellerParser>(&to_json);
}
}  // namespace drivers::tools
