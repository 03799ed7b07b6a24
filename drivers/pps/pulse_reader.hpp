// SPDX-License-Identifier: Apache-2.0
// Asio glue for a PulseSource: waits for its fd with
// posix::stream_descriptor::async_wait(wait_read), drains every pending edge,
// drops duplicates (sequence not newer than the last one) and hands new edges
// to the sink on the I/O thread. The descriptor is release()d, never closed:
// the source (libgpiod, timerfd, pipe) owns its fd.
#pragma once
#include <functional>
#include <memory>

#include <boost/asio/io_context.hpp>
#include <boost/asio/posix/stream_descriptor.hpp>
#include <boost/asio/steady_timer.hpp>

#include "drivers/pps/pulse_source.hpp"
#include "drivers/transport/rate_limited_log.hpp"
#include "drivers/transport/transport.hpp"

namespace drivers {

using PulseSink = std::function<void(const PulseEdge&)>;

struct PulseReaderStats {
  std::uint64_t edges = 0;
  std::uint64_t duplicates = 0;
  std::uint64_t errors = 0;
};

class PulseReader final : public std::enable_shared_from_this<PulseReader> {
 public:
  PulseReader(boost::asio::io_context& io, std::unique_ptr<PulseSource> source, PulseSink sink, LogFn log = {},
              std::chrono::milliseconds error_retry = std::chrono::milliseconds(500));
  ~PulseReader();
  void start();
  void stop();
  std::string_view name() const { return source_->name(); }
  PulseClock clock() const { return source_->clock(); }
  const PulseReaderStats& stats() const { return stats_; }

 private:
  void wait();
  void drain();
  void retry_later(const char* what, const std::string& why);

  std::unique_ptr<PulseSource> source_;
  PulseSink sink_;
  RateLimitedLog log_;
  boost::asio::posix::stream_descriptor sd_;
  boost::asio::steady_timer retry_timer_;
  std::chrono::milliseconds error_retry_;
  PulseReaderStats stats_;
  std::uint64_t last_seq_ = 0;
  bool have_last_ = false;
  bool running_ = false;
};

}  // namespace drivers
