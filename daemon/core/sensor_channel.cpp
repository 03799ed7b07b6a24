// SPDX-License-Identifier: Apache-2.0
#include "daemon/core/sensor_channel.hpp"

#include "daemon/core/latency_trace.hpp"
#include "daemon/core/sensor_decoder.hpp"

namespace navd {

SensorChannel::SensorChannel(SensorIndex index, const SensorOptions& sensor, const DaemonConfig& cfg, UtcClock& utc,
                             NavInputSink& sink, ShipPoseStore* ships)
    : index_(index), sensor_(sensor), utc_(utc), sink_(sink) {
  decoder_ = make_decoder(*this, sensor_, cfg, utc, ships);
}

SensorChannel::~SensorChannel() = default;

void SensorChannel::on_chunk(const drivers::RxChunk& chunk) {
  bytes_ += chunk.bytes.size();
  last_rx_ns_ = chunk.t_rx_ns;
  const std::uint64_t before = messages_;
  if (decoder_) decoder_->feed(chunk);
  if (messages_ != before) {
    last_good_rx_ns_ = chunk.t_rx_ns;
    have_good_ = true;
  }
}

void SensorChannel::visit_state(nav::StateArchive& a, const std::string& prefix) {
  if (decoder_) decoder_->visit_state(a, prefix);
}

void SensorChannel::on_stream_break() {
  if (decoder_) decoder_->finish();
}

void SensorChannel::emit_imu(const ImuInput& in) {
  ImuInput with_utc = in;
  with_utc.utc_unix_ns = utc_.utc_from_mono(in.sample.t.ns);
  with_utc.queued_trace_ns = trace_clock_ns();
  if (!sink_.push_imu(with_utc)) ++overflows_;
}

void SensorChannel::emit_aiding(const AidingInput& in) {
  if (const auto* d = std::get_if<nav::DvlVelocity>(&in.m)) dvl_report_ = {d->altitude_m, d->valid};
  if (!sink_.push_aiding(in)) ++overflows_;
}

void SensorChannel::fill(SensorHealth& h, std::int64_t now_ns) {
  // Rate over windows of at least one second (a 1 Hz sensor must not flicker 0 / 2 Hz).
  if (rate_since_ns_ == 0) rate_since_ns_ = now_ns;
  const double window_s = static_cast<double>(now_ns - rate_since_ns_) * 1e-9;
  if (window_s >= 2.0) {
    rate_hz_ = static_cast<double>(messages_ - messages_at_rate_) / window_s;
    messages_at_rate_ = messages_;
    rate_since_ns_ = now_ns;
  }
  h.name = sensor_.name;
  h.kind = sensor_.kind;
  h.protocol = sensor_.protocol;
  h.state = state_;
  h.rate_hz = rate_hz_;
  h.age_s = have_good_ ? static_cast<double>(now_ns - last_good_rx_ns_) * 1e-9 : -1.0;
  h.stale = !have_good_ || h.age_s > sensor_.stale_timeout_s;
  h.messages = messages_;
  h.bytes = bytes_;
  h.reopens = reopens_;
  h.queue_overflows = overflows_;
  h.altitude_m = dvl_report_.altitude_m;
  h.bottom_lock = dvl_report_.bottom_lock;
  h.rejects.clear();
  if (decoder_)
    decoder_->counters().for_each([&](std::string_view name, std::uint64_t n) {
      if (n > 0) h.rejects.emplace_back(std::string(name), n);
    });
  for (std::size_t i = 1; i < kBridgeRejectCount; ++i)
    if (bridge_rejects_[i] > 0) h.rejects.emplace_back(to_string(static_cast<BridgeReject>(i)), bridge_rejects_[i]);
}

void SensorChannel::fill_time_sync(TimeSyncHealth& h) const {
  if (decoder_) decoder_->fill_time_sync(h);
}

}  // namespace navd
