// navdecode adapters: --protocol wl-dvl (Water Linked TCP JSON),
// wl-dvl-serial (Water Linked serial wrz) and pd6 (Teledyne RDI PD6).
#include "drivers/dvl/pd6.hpp"
#include "drivers/dvl/wl_json.hpp"
#include "drivers/dvl/wl_serial.hpp"
#include "drivers/tools/decoders.hpp"
#include "drivers/tools/json_dvl.hpp"

namespace drivers::tools {
namespace {

template <class Parser>
class DvlDecoder final : public Decoder {
 public:
  void feed(std::span<const std::uint8_t> bytes, std::int64_t t_rx_ns, const Emit& emit) override {
    parser_.feed({bytes, t_rx_ns}, [&](const auto& m, std::string_view line) {
      if constexpr (std::is_same_v<Parser, dvl::Pd6Parser>) emit(pd6_to_json(m, line));
      else emit(wl_to_json(m));
    });
  }
  void finish(const Emit&) override { parser_.finish(); }
  nlohmann::json stats() const override { return counters_json(parser_.counters()); }

 private:
  Parser parser_;
};

std::unique_ptr<Decoder> make_wl(const DecodeOptions&) { return std::make_unique<DvlDecoder<dvl::WlJsonParser>>(); }
std::unique_ptr<Decoder> make_wl_serial(const DecodeOptions&) { return std::make_unique<DvlDecoder<dvl::WlSerialParser>>(); }
std::unique_ptr<Decoder> make_pd6(const DecodeOptions&) { return std::make_unique<DvlDecoder<dvl::Pd6Parser>>(); }

}  // namespace
}  // namespace drivers::tools

NAVD_REGISTER_DECODER("wl-dvl", "Water Linked DVL-A50/A125 TCP JSON", &drivers::tools::make_wl)
NAVD_REGISTER_DECODER("wl-dvl-serial", "Water Linked DVL-A50/A125 serial (wrz, CRC-8)", &drivers::tools::make_wl_serial)
NAVD_REGISTER_DECODER("pd6", "Teledyne RDI PD6 (also Water Linked PD6 output)", &drivers::tools::make_pd6)
