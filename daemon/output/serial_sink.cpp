// SPDX-License-Identifier: Apache-2.0
#include "daemon/output/serial_sink.hpp"

#include <boost/asio/write.hpp>

namespace navd {

namespace asio = boost::asio;
using boost::system::error_code;

SerialSink::SerialSink(asio::io_context& io, SerialSinkOptions opt, drivers::LogFn log)
    : opt_(std::move(opt)),
      log_(std::move(log), drivers::mono_now_ns, std::chrono::milliseconds(2000)),
      serial_(io, opt_.device, opt_.baud, opt_.backoff) {
  pending_.reserve(opt_.max_backlog_bytes);
  inflight_.reserve(opt_.max_backlog_bytes);
}

void SerialSink::start() {
  if (running_) return;
  running_ = true;
  open();
}

void SerialSink::open() {
  if (!running_) return;
  if (const auto failure = serial_.open()) return fail(failure->what, failure->ec);
  log_(opt_.name + ": opened " + opt_.device);
}

void SerialSink::fail(const std::string& what, const error_code& ec) {
  ++errors_;
  log_(opt_.name + ": " + what + ": " + ec.message() + " (reopening)");
  dropped_bytes_ += pending_.size() + inflight_.size();
  pending_.clear();
  inflight_.clear();
  writing_ = false;
  if (!running_) return serial_.close();
  serial_.close_and_retry([this, self = shared_from_this()] {
    if (running_ && !serial_.is_open()) open();
  });
}

void SerialSink::send(std::string_view text) {
  if (!serial_.is_open() || pending_.size() + inflight_.size() + text.size() > opt_.max_backlog_bytes) {
    dropped_bytes_ += text.size();
    return;
  }
  sentences_ += count_sentences(text);
  pending_.append(text);
  if (!writing_) write();
}

void SerialSink::write() {
  if (pending_.empty()) return;
  inflight_.swap(pending_);
  writing_ = true;
  asio::async_write(serial_.port(), asio::buffer(inflight_), [this, self = shared_from_this()](const error_code& ec, std::size_t n) {
    if (ec == asio::error::operation_aborted || !running_) return;
    writing_ = false;
    if (ec) return fail("write " + opt_.device, ec);
    bytes_ += n;
    inflight_.clear();
    write();
  });
}

void SerialSink::stop() {
  running_ = false;
  serial_.stop();
  pending_.clear();
  inflight_.clear();
  writing_ = false;
}

void SerialSink::reopen() {
  const bool was_running = running_;
  stop();
  if (was_running) start();
}

void SerialSink::fill(OutputHealth& h) const {
  h.sink = NmeaSinkKind::serial;
  h.endpoint = opt_.device + " " + std::to_string(opt_.baud);
  h.open = serial_.is_open();
  h.sentences += sentences_;
  h.bytes += bytes_;
  h.errors += errors_;
  h.dropped_bytes += dropped_bytes_;
}

}  // namespace navd
