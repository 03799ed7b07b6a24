// SPDX-License-Identifier: Apache-2.0
// The per-protocol part of a sensor channel: which parser, which bridge, which clock.
#include <variant>

#include "daemon/bridge/depth_bridge.hpp"
#include "daemon/bridge/dvl_bridge.hpp"
#include "daemon/bridge/gnss_bridge.hpp"
#include "daemon/bridge/kvh_bridge.hpp"
#include "daemon/bridge/validity_time.hpp"
#include "daemon/clock/imu_clock.hpp"
#include "daemon/core/sensor_channel.hpp"
#include "daemon/core/sensor_decoder.hpp"
#include "daemon/core/bridged_emit.hpp"
#include "daemon/core/dive_decoders.hpp"
#include "daemon/core/parser_bridge_decoder.hpp"
#include "drivers/depth/keller.hpp"
#include "drivers/depth/prvat.hpp"
#include "drivers/dvl/pd6.hpp"
#include "drivers/dvl/wl_json.hpp"
#include "drivers/dvl/wl_serial.hpp"
#include "drivers/kvh/kvh_parser.hpp"
#include "drivers/nmea/parser.hpp"

namespace navd {

namespace {

class KvhDecoder final : public SensorChannel::Decoder {
 public:
  KvhDecoder(SensorChannel& ch, const SensorOptions& s, const ClockOptions& c)
      : ch_(ch), parser_(s.kvh), clock_(s.kvh.data_rate_hz, c), bridge_(s) {}
  void feed(const drivers::RxChunk& c) override {
    parser_.feed(c, [&](const drivers::kvh::KvhMessage& m) {
      if (const auto* s = std::get_if<drivers::kvh::KvhSample>(&m)) on_sample(*s);  // BIT: counted by the parser
    });
  }
  void finish() override {
    parser_.finish();
    parser_.reset();
    broken_ = true;
  }
  const drivers::RejectCounters& counters() const override { return parser_.counters(); }
  void fill_time_sync(TimeSyncHealth& h) const override { clock_.fill(h); }
  void visit_state(nav::StateArchive& a, const std::string& prefix) override {
    clock_.visit_state(a, prefix + "imu_clock.");
    std::int64_t broken = broken_;
    a.integers(prefix + "broken", &broken, 1);
    broken_ = broken != 0;
    skipped_at_last_ = parser_.stats().bytes_skipped;  // a restored channel's parser starts afresh
  }

 private:
  void on_sample(const drivers::kvh::KvhSample& s) {
    ch_.count_good();
    // Contiguous: no byte skipped and no stream break since the previous frame.
    const std::uint64_t skipped = parser_.stats().bytes_skipped;
    const bool contiguous = !broken_ && skipped == skipped_at_last_;
    skipped_at_last_ = skipped;
    broken_ = false;
    const ImuTime t = clock_.update(s.t_rx_ns, s.raw.seq, s.lost_before, contiguous);
    const BridgeResult<nav::ImuSample> r = bridge_.map(s, t.t, t.dt_s);
    if (!r.value) {
      ch_.count_reject(r.reject);
      return;
    }
    ch_.emit_imu(ImuInput{ch_.index(), nav::Time{s.t_rx_ns}, *r.value, t.lost_before, std::nullopt});  // UTC: the channel adds it
  }

  SensorChannel& ch_;
  bool broken_ = true;  // before the first frame there is no "previous" one
  std::uint64_t skipped_at_last_ = 0;
  drivers::kvh::KvhParser parser_;
  ImuClock clock_;
  KvhBridge bridge_;
};

class NmeaGnssDecoder final : public SensorChannel::Decoder {
 public:
  NmeaGnssDecoder(SensorChannel& ch, const SensorOptions& s, UtcClock& utc) : ch_(ch), utc_(utc), gnss_(s) {}
  void feed(const drivers::RxChunk& c) override {
    parser_.feed(c, [&](const drivers::nmea::Message& m, const drivers::nmea::Sentence&) {
      ch_.count_good();
      const GnssOutput out = gnss_.feed(m);
      // The time first: the GGA of this epoch is then resolved through the newest mapping.
      if (out.utc_time) utc_.on_gnss_time(out.utc_time->utc_unix_ns, out.utc_time->t_rx_ns);
      if (out.position) emit(ch_, utc_, *out.position, c.t_rx_ns);
      if (out.velocity) emit(ch_, utc_, *out.velocity, c.t_rx_ns);
      if (out.heading) emit(ch_, utc_, *out.heading, c.t_rx_ns);
      if (out.reject != BridgeReject::none) ch_.count_reject(out.reject);
    });
  }
  void finish() override { parser_.finish(); }
  const drivers::RejectCounters& counters() const override { return parser_.counters(); }
  /// The epoch's GST may come after its GGA: the next GGA takes its sigmas from this one.
  void visit_state(nav::StateArchive& a, const std::string& prefix) override {
    drivers::nmea::Gst g = gnss_.last_gst().value_or(drivers::nmea::Gst{});
    std::optional<double>* v[] = {&g.rms_m, &g.sigma_major_m, &g.sigma_minor_m, &g.orientation_deg,
                                  &g.sigma_lat_m, &g.sigma_lon_m, &g.sigma_alt_m};
    std::int64_t i[13] = {gnss_.last_gst().has_value(), g.t_rx_ns, g.talker.c[0], g.talker.c[1], g.utc.has_value(),
                          g.utc ? g.utc->ns : 0};
    double x[7] = {};
    for (std::size_t k = 0; k < 7; ++k) i[6 + k] = v[k]->has_value(), x[k] = v[k]->value_or(0.0);
    a.integers(prefix + "gst.integers", i, 13);
    a.reals(prefix + "gst.values", x, 7);
    if (!a.reading() || !i[0]) return;
    g.t_rx_ns = i[1];
    g.talker.c = {static_cast<char>(i[2]), static_cast<char>(i[3])};
    g.utc = i[4] ? std::optional<drivers::nmea::TimeOfDay>(drivers::nmea::TimeOfDay{i[5]}) : std::nullopt;
    for (std::size_t k = 0; k < 7; ++k) *v[k] = i[6 + k] ? std::optional<double>(x[k]) : std::nullopt;
    gnss_.on_gst(g);
  }

 private:
  SensorChannel& ch_;
  UtcClock& utc_;
  drivers::nmea::NmeaParser parser_;
  GnssAssembler gnss_;
};

drivers::depth::KellerOptions keller_options(const SensorOptions& s) {
  drivers::depth::KellerOptions o;
  o.address = s.keller_address;
  o.depth = s.depth;
  return o;
}

/// Water Linked JSON (TCP) or serial (wrz): the same messages; velocities are bridged, the
/// others (dead reckoning reports, ...) only counted.
template <class Parser>
using WlDecoder = ParserBridgeDecoder<Parser, DvlBridge, Alternative<drivers::dvl::WlVelocity>>;
using Pd6Decoder = ParserBridgeDecoder<drivers::dvl::Pd6Parser, DvlBridge, Alternative<drivers::dvl::Pd6Velocity>>;
using PrvatDecoder = ParserBridgeDecoder<drivers::depth::DepthParser, DepthBridge>;
using KellerDecoder =
    ParserBridgeDecoder<drivers::depth::KellerParser, DepthBridge, Alternative<drivers::depth::KellerReading>>;

}  // namespace

std::unique_ptr<SensorChannel::Decoder> make_decoder(SensorChannel& ch, const SensorOptions& s, const DaemonConfig& cfg,
                                                     UtcClock& utc, ShipPoseStore* ships) {
  switch (s.protocol) {
    case Protocol::kvh1750: return std::make_unique<KvhDecoder>(ch, s, cfg.clock);
    case Protocol::nmea:
      if (s.kind == SensorKind::ship_pose) return make_ship_pose_decoder(ch, s, utc, ships);
      return std::make_unique<NmeaGnssDecoder>(ch, s, utc);
    case Protocol::wl_dvl: return std::make_unique<WlDecoder<drivers::dvl::WlJsonParser>>(ch, utc, DvlBridge(s));
    case Protocol::wl_dvl_serial:
      return std::make_unique<WlDecoder<drivers::dvl::WlSerialParser>>(ch, utc, DvlBridge(s));
    case Protocol::pd6: return std::make_unique<Pd6Decoder>(ch, utc, DvlBridge(s));
    case Protocol::prvat: return std::make_unique<PrvatDecoder>(ch, utc, DepthBridge(s), s.depth);
    case Protocol::keller: return std::make_unique<KellerDecoder>(ch, utc, DepthBridge(s), keller_options(s));
    case Protocol::gga_usbl:
    case Protocol::ptsag:
    case Protocol::psimssb: return make_usbl_decoder(ch, s, cfg, utc, ships);
    case Protocol::minisvs: return make_sound_velocity_decoder(ch, s, utc);
    case Protocol::gpiod:
    case Protocol::kernel_pps:
    case Protocol::sim_pps: return nullptr;  // edges, not a byte stream: the daemon feeds the UtcClock
  }
  return nullptr;
}

}  // namespace navd
