// SPDX-License-Identifier: Apache-2.0
#include "daemon/output/udp_sink.hpp"

#include <boost/asio/ip/address.hpp>

namespace navd {

namespace asio = boost::asio;
using asio::ip::udp;
using boost::system::error_code;

UdpSink::UdpSink(asio::io_context& io, UdpSinkOptions opt, drivers::LogFn log)
    : io_(io),
      opt_(std::move(opt)),
      log_(std::move(log), drivers::mono_now_ns, std::chrono::milliseconds(2000)),
      socket_(io) {}

void UdpSink::start() { open(); }

void UdpSink::open() {
  error_code ec;
  have_dest_ = false;
  const auto addr = asio::ip::make_address(opt_.host, ec);
  if (!ec) {
    dest_ = udp::endpoint(addr, opt_.port);
  } else {
    // A host name: resolved once here (configuration/SIGHUP time), not per sentence.
    udp::resolver resolver(io_);
    const auto results = resolver.resolve(opt_.host, std::to_string(opt_.port), ec);
    if (ec || results.empty()) {
      ++errors_;
      log_(opt_.name + ": cannot resolve " + opt_.host + ": " + ec.message());
      return;
    }
    dest_ = *results.begin();
  }
  socket_.open(dest_.protocol(), ec);
  if (!ec && opt_.broadcast) socket_.set_option(asio::socket_base::broadcast(true), ec);
  if (!ec) socket_.non_blocking(true, ec);
  if (ec) {
    ++errors_;
    log_(opt_.name + ": cannot open UDP socket: " + ec.message());
    error_code ignored;
    socket_.close(ignored);
    return;
  }
  have_dest_ = true;
}

void UdpSink::stop() {
  error_code ignored;
  socket_.close(ignored);
  have_dest_ = false;
}

void UdpSink::reopen() {
  stop();
  open();
}

void UdpSink::send(std::string_view text) {
  if (!have_dest_ || !socket_.is_open()) {
    dropped_bytes_ += text.size();
    return;
  }
  while (!text.empty()) {
    const std::size_t end = text.find("\r\n");
    const std::size_t len = end == std::string_view::npos ? text.size() : end + 2;
    error_code ec;
    const std::size_t n = socket_.send_to(asio::buffer(text.data(), len), dest_, 0, ec);
    if (ec || n != len) {
      // ECONNREFUSED (nobody listening, reported by ICMP), EAGAIN, ENETUNREACH: drop, count.
      ++errors_;
      dropped_bytes_ += len;
      if (ec) log_(opt_.name + ": send to " + opt_.host + ":" + std::to_string(opt_.port) + ": " + ec.message());
    } else {
      ++sentences_;
      bytes_ += len;
    }
    text.remove_prefix(len);
  }
}

void UdpSink::fill(OutputHealth& h) const {
  h.sink = NmeaSinkKind::udp;
  h.endpoint = "udp " + opt_.host + ":" + std::to_string(opt_.port) + (opt_.broadcast ? " broadcast" : "");
  h.open = have_dest_ && socket_.is_open();
  h.sentences += sentences_;
  h.bytes += bytes_;
  h.errors += errors_;
  h.dropped_bytes += dropped_bytes_;
}

}  // namespace navd
