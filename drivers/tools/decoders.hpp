// navdecode's protocol decoder registry (the coordination point between the
// engineers who own the protocols).
//
// Each protocol adapter is one file, drivers/tools/decode_<proto>.cpp, that
// defines a Decoder subclass and registers it with NAVD_REGISTER_DECODER. The
// tools CMakeLists globs decode_*.cpp into the navdecode executable and links
// every drivers_* library that exists, so adding a protocol (e.g.
// decode_kvh.cpp for `--protocol kvh1750`) needs no edit to any shared file.
//
// Output contract (see issue 4): one JSON object per decoded message, every
// object has "type"; then main prints one {"stats": {...}} line built from
// Decoder::stats() (counters by reason, snake_case names from
// drivers/common/reject_counters). Decoders never throw on bad input.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "drivers/common/reject_counters.hpp"

namespace drivers::tools {

struct DecodeOptions {
  std::string format;  ///< "--format": A, B or C (KVH); empty if not given
  // KVH output settings (=DR, =ANGFMT, =ANGUNITS, accelerometer mode); empty/0 = the parser's
  // (unconfirmed) defaults.
  double rate_hz = 0.0;    ///< "--rate-hz"
  std::string kvh_gyro;    ///< "--kvh-gyro": delta | rate
  std::string kvh_angle;   ///< "--kvh-angle": rad | deg
  std::string kvh_accel;   ///< "--kvh-accel": g | dv (delta velocity in m/s)
};

/// Receives each decoded message as a JSON object.
using Emit = std::function<void(const nlohmann::json&)>;

class Decoder {
 public:
  virtual ~Decoder() = default;
  /// Bytes of one read, stamped with CLOCK_MONOTONIC ns.
  virtual void feed(std::span<const std::uint8_t> bytes, std::int64_t t_rx_ns, const Emit& emit) = 0;
  /// End of input (count a truncated last frame, flush).
  virtual void finish(const Emit& emit) = 0;
  /// The "stats" object: counters by reason, plus anything protocol specific.
  virtual nlohmann::json stats() const = 0;
};

struct DecoderInfo {
  std::string name;  ///< the --protocol value
  std::string help;
  /// Returns nullptr (after printing why to stderr) on unusable options.
  std::unique_ptr<Decoder> (*make)(const DecodeOptions&);
};

/// Adds a decoder (called from static initialisers); returns true.
bool register_decoder(DecoderInfo info);
/// All registered decoders, sorted by name.
std::vector<DecoderInfo> registered_decoders();

/// Helper for stats(): {"good": n, "<reason>": n, ...} for every reason.
nlohmann::json counters_json(const RejectCounters& c);

/// The Decoder of a drivers parser with the usual feed(chunk, callback) /
/// finish() / counters(): every good message is emitted as to_json(the
/// callback's arguments: the message, and the line or sentence where the
/// parser passes one); stats() is counters_json(counters()).
template <class Parser, class ToJson>
class ParserDecoder final : public Decoder {
 public:
  explicit ParserDecoder(ToJson to_json) : to_json_(std::move(to_json)) {}
  void feed(std::span<const std::uint8_t> bytes, std::int64_t t_rx_ns, const Emit& emit) override {
    parser_.feed({bytes, t_rx_ns}, [&](const auto&... args) { emit(to_json_(args...)); });
  }
  void finish(const Emit&) override { parser_.finish(); }
  nlohmann::json stats() const override { return counters_json(parser_.counters()); }

 private:
  Parser parser_;
  ToJson to_json_;
};

template <class Parser, class ToJson>
std::unique_ptr<Decoder> make_parser_decoder(ToJson to_json) {
  return std::make_unique<ParserDecoder<Parser, ToJson>>(std::move(to_json));
}

}  // namespace drivers::tools

#define NAVD_DETAIL_CAT2(a, b) a##b
#define NAVD_DETAIL_CAT(a, b) NAVD_DETAIL_CAT2(a, b)
/// NAVD_REGISTER_DECODER("nmea", "NMEA 0183 sentences", &make_nmea_decoder);
#define NAVD_REGISTER_DECODER(name, help, factory)                                  \
  namespace {                                                                       \
  [[maybe_unused]] const bool NAVD_DETAIL_CAT(navd_registered_, __LINE__) =         \
      ::drivers::tools::register_decoder({name, help, factory});                    \
  }
