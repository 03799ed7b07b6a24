// SPDX-License-Identifier: Apache-2.0
#include "daemon/output/nmea_output.hpp"

#include "daemon/output/serial_sink.hpp"
#include "daemon/output/tcp_server_sink.hpp"
#include "daemon/output/udp_sink.hpp"

namespace navd {

NmeaOutput::NmeaOutput(std::string name, std::shared_ptr<NmeaSink> sink)
    : name_(std::move(name)), sink_(std::move(sink)) {}

NmeaOutput::~NmeaOutput() { sink_->stop(); }

void NmeaOutput::start() { sink_->start(); }
void NmeaOutput::stop() { sink_->stop(); }
void NmeaOutput::reopen() { sink_->reopen(); }

void NmeaOutput::send(std::string_view sentences, std::uint64_t refused) {
  refused_ += refused;
  if (!sentences.empty()) sink_->send(sentences);
}

OutputHealth NmeaOutput::health() const {
  OutputHealth h;
  h.name = name_;
  sink_->fill(h);
  h.refused_sentences = refused_;
  return h;
}

std::unique_ptr<NmeaOutput> make_nmea_output(boost::asio::io_context& io, const NmeaOutputOptions& opt,
                                             drivers::LogFn log) {
  static_cast<void>(NmeaComposer(opt));  // the options' check
  const std::string name = opt.name.empty() ? "nmea" : opt.name;
  std::shared_ptr<NmeaSink> sink;
  switch (opt.sink) {
    case NmeaSinkKind::udp:
      sink = std::make_shared<UdpSink>(io, UdpSinkOptions{name, opt.host, opt.port, opt.broadcast}, std::move(log));
      break;
    case NmeaSinkKind::tcp_server:
      sink = std::make_shared<TcpServerSink>(
          io, TcpServerSinkOptions{name, opt.host, opt.port, opt.max_clients, opt.max_client_backlog_bytes},
          std::move(log));
      break;
    case NmeaSinkKind::serial: {
      SerialSinkOptions so;
      so.name = name;
      so.device = opt.device;
      so.baud = opt.baud;
      sink = std::make_shared<SerialSink>(io, std::move(so), std::move(log));
      break;
    }
  }
  return std::make_unique<NmeaOutput>(name, std::move(sink));
}

}  // namespace navd
