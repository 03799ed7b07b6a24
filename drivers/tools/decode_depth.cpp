// SPDX-License-Identifier: Apache-2.0
// navdecode adapter: --protocol depth-prvat (Valeport $PRVAT + NMEA DBT/DPT),
// depth computed with the default DepthConfig (1025 kg/m^3, 101325 Pa,
// absolute pressure).
#include "drivers/depth/prvat.hpp"
#include "drivers/tools/decoders.hpp"

namespace drivers::tools {
namespace {

nlohmann::json opt(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }

struct Visitor {
  const nmea::Sentence& s;
  nlohmann::json operator()(const std::monostate&) const { return {{"type", "none"}}; }
  nlohmann::json operator()(const depth::Prvat& m) const {
    return {{"type", "PRVAT"}, {"talker", std::string(s.talker)}, {"sentence", std::string(s.raw)},
            {"altitude_m", opt(m.altitude_m)}, {"pressure_pa", opt(m.pressure_pa)},
            {"depth_m", opt(m.depth_m)}};
  }
  nlohmann::json operator()(const nmea::Dbt& m) const {
    return {{"type", "DBT"}, {"talker", std::string(s.talker)}, {"sentence", std::string(s.raw)},
            {"depth_m", opt(m.depth_m)}};
  }
  nlohmann::json operator()(const nmea::Dpt& m) const {
    return {{"type", "DPT"}, {"talker", std::string(s.talker)}, {"sentence", std::string(s.raw)},
            {"depth_m", opt(m.depth_m)}, {"offset_m", opt(m.offset_m)}};
  }
};

nlohmann::json to_json(const depth::DepthMessage& m, const nmea::Sentence& s) { return std::visit(Visitor{s}, m); }

}  // namespace

std::unique_ptr<Decoder> make_prvat_decoder(const DecodeOptions&) {
  return make_parser_decoder<depth::DepthParser>(&to_json);
}
}  // namespace drivers::tools
