// SPDX-License-Identifier: Apache-2.0
#include "daemon/app/nmea_outputs.hpp"

#include <exception>

#include "daemon/log/log.hpp"

namespace navd {

void NmeaOutputs::start() {
  outputs_.resize(cfg_.outputs.size());
  for (std::size_t i = 0; i < cfg_.outputs.size(); ++i) {
    const NmeaOutputOptions& o = cfg_.outputs[i];
    try {
      auto out = make_nmea_output(io_, o, log::source_logger(o.name));
      out->start();
      outputs_[i] = std::move(out);
    } catch (const std::exception& e) {
      log::error("output {}: {}", o.name, e.what());
      warnings_.push_back("output " + o.name + " not running: " + e.what());
    }
  }
}

bool NmeaOutputs::send(const NmeaChunk& c) {
  if (c.output >= outputs_.size() || !outputs_[c.output]) return false;
  outputs_[c.output]->send(c.view(), c.refused);
  return true;
}

void NmeaOutputs::fill(DaemonHealth& h) const {
  for (const auto& o : outputs_)
    if (o) h.outputs.push_back(o->health());
}

void NmeaOutputs::reopen() {
  for (auto& o : outputs_)
    if (o) o->reopen();
}

void NmeaOutputs::stop() {
  for (auto& o : outputs_)
    if (o) o->stop();
}

void NmeaOutputs::report_lost(std::uint64_t lost_total) {
  if (lost_total <= lost_reported_) return;
  log::warn("NMEA output: {} steps' sentences lost (I/O thread too slow to take them)", lost_total - lost_reported_);
  lost_reported_ = lost_total;
}

}  // namespace navd
