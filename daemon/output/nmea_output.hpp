// SPDX-License-Identifier: Apache-2.0
// One configured NMEA output on the I/O thread: the sink the sentences composed after each
// navigation step (step_outputs.hpp) are handed to, and the output's health. Destroy it
// before its io_context (the sink's sockets belong to that context).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>

#include <boost/asio/io_context.hpp>

#include "daemon/config/options.hpp"
#include "daemon/state/health.hpp"
#include <string_view>

#include "daemon/output/nmea_composer.hpp"
#include "daemon/output/nmea_sink.hpp"
#include "drivers/transport/transport.hpp"

namespace navd {

class NmeaOutput {
 public:
  NmeaOutput(std::string name, std::shared_ptr<NmeaSink> sink);
  NmeaOutput(const NmeaOutput&) = delete;
  NmeaOutput& operator=(const NmeaOutput&) = delete;
  ~NmeaOutput();  ///< stops the sink

  void start();
  void stop();
  void reopen();  ///< SIGHUP

  /// Hands one step's sentences to the sink in one call; `refused` counts the sentences the
  /// encoder refused at that step.
  void send(std::string_view sentences, std::uint64_t refused);

  OutputHealth health() const;
  NmeaSink& sink() { return *sink_; }

 private:
  std::string name_;
  std::shared_ptr<NmeaSink> sink_;
  std::uint64_t refused_ = 0;
};

/// The sink named by opt.sink (udp, tcp_server, serial).
/// Throws std::invalid_argument on options the composer refuses (configuration time only), so
/// an output that could never send anything is reported instead of started.
std::unique_ptr<NmeaOutput> make_nmea_output(boost::asio::io_context& io, const NmeaOutputOptions& opt,
                                             drivers::LogFn log);

}  // namespace navd
