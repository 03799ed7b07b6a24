// SPDX-License-Identifier: Apache-2.0
// The configured NMEA outputs (UDP, TCP server, serial), by DaemonConfig::outputs index: started
// once, each one that fails to start reported and left out (navigation goes on without it); the
// navigation thread's sentences handed to theirs; reopened on SIGHUP.
#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <boost/asio/io_context.hpp>

#include "daemon/config/options.hpp"
#include "daemon/core/nmea_chunk.hpp"
#include "daemon/output/nmea_output.hpp"
#include "daemon/state/health.hpp"

namespace navd {

class NmeaOutputs {
 public:
  /// `warnings` collects an output that could not start.
  NmeaOutputs(boost::asio::io_context& io, const DaemonConfig& cfg, std::vector<std::string>& warnings)
      : io_(io), cfg_(cfg), warnings_(warnings) {}

  void start();
  /// False when the chunk's output is not running (nothing sent).
  bool send(const NmeaChunk& c);
  void fill(DaemonHealth& h) const;
  void reopen();
  void stop();
  /// Logs the steps' sentences lost since the last call (`lost_total`: NavThread::nmea_overflows()).
  void report_lost(std::uint64_t lost_total);
  std::size_t size() const { return outputs_.size(); }

 private:
  boost::asio::io_context& io_;
  const DaemonConfig& cfg_;
  std::vector<std::string>& warnings_;
  std::vector<std::unique_ptr<NmeaOutput>> outputs_;  // null: not running
  std::uint64_t lost_reported_ = 0;
};

}  // namespace navd
