// SPDX-License-Identifier: Apache-2.0
#include "drivers/pps/pulse_reader.hpp"

#include <boost/asio/error.hpp>

namespace drivers {

namespace asio = boost::asio;
using boost::system::error_code;

const char* to_string(PulseClock c) noexcept { return c == PulseClock::monotonic ? "monotonic" : "realtime"; }

PulseReader::PulseReader(asio::io_context& io, std::unique_ptr<PulseSource> source, PulseSink sink, LogFn log,
                         std::chrono::milliseconds error_retry)
    : source_(std::move(source)),
      sink_(std::move(sink)),
      log_(std::move(log), mono_now_ns, std::chrono::milliseconds(2000)),
      sd_(io),
      retry_timer_(io),
      error_retry_(error_retry) {}

PulseReader::~PulseReader() {
  if (sd_.is_open()) sd_.release();  // the source closes its own fd
}

void PulseReader::start() {
  if (running_) return;
  error_code ec;
  sd_.assign(source_->fd(), ec);
  if (ec) {
    ++stats_.errors;
    log_(std::string(source_->name()) + ": cannot watch fd: " + ec.message());
    return;
  }
  running_ = true;
  wait();
}

void PulseReader::stop() {
  running_ = false;
  retry_timer_.cancel();
  if (sd_.is_open()) {
    error_code ignored;
    sd_.cancel(ignored);
    sd_.release();
  }
}

void PulseReader::wait() {
  sd_.async_wait(asio::posix::stream_descriptor::wait_read, [this, self = shared_from_this()](const error_code& ec) {
    if (ec == asio::error::operation_aborted || !running_) return;
    if (ec) return retry_later("wait", ec.message());
    drain();
  });
}

void PulseReader::retry_later(const char* what, const std::string& why) {
  ++stats_.errors;
  log_(std::string(source_->name()) + ": " + what + ": " + why);
  retry_timer_.expires_after(error_retry_);  // no busy loop on a persistent error
  retry_timer_.async_wait([this, self = shared_from_this()](const error_code& tec) {
    if (!tec && running_) wait();
  });
}

void PulseReader::drain() {
  // Drain everything pending: Asio's epoll registration is edge-triggered.
  for (;;) {
    std::error_code ec;
    const auto edge = source_->read(ec);
    if (ec) return retry_later("read", ec.message());
    if (!edge) break;
    if (have_last_ && edge->sequence <= last_seq_) {
      ++stats_.duplicates;
      continue;
    }
    have_last_ = true;
    last_seq_ = edge->sequence;
    ++stats_.edges;
    if (sink_) sink_(*edge);
  }
  wait();
}

}  // namespace drivers
