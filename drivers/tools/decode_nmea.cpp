// navdecode adapter: --protocol nmea (NMEA 0183, drivers/nmea).
#include "drivers/nmea/parser.hpp"
#include "drivers/tools/decoders.hpp"
#include "drivers/tools/json_nmea.hpp"

namespace drivers::tools {
namespace {

class NmeaDecoder final : public Decoder {
 public:
  void feed(std::span<const std::uint8_t> bytes, std::int64_t t_rx_ns, const Emit& emit) override {
    parser_.feed({bytes, t_rx_ns}, [&](const nmea::Message& m, const nmea::Sentence& s) {
      emit(nmea_to_json(m, s));
    });
  }
  void finish(const Emit&) override { parser_.finish(); }
  nlohmann::json stats() const override { return counters_json(parser_.counters()); }

 private:
  nmea::NmeaParser parser_;
};

std::unique_ptr<Decoder> make(const DecodeOptions&) { return std::make_unique<NmeaDecoder>(); }

}  // namespace
}  // namespace drivers::tools

NAVD_REGISTER_DECODER("nmea", "NMEA 0183: GGA RMC GST ZDA VTG HDT DBT DPT PASHR", &drivers::tools::make)
