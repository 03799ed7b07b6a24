// SPDX-License-Identifier: Apache-2.0
// NMEA sinks on real sockets: UDP received on a loopback socket; the TCP server feeding five
// clients the same bytes, dropping a client that never reads once its backlog is full while
// the others keep receiving, enforcing max_clients, and leaking no descriptor; the serial sink
// on a pseudo-terminal. The test thread runs the io_context itself (poll), so nothing here
// depends on timing; loops are bounded by iteration counts, not clocks.
#include <gtest/gtest.h>

#include <dirent.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <pty.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include <boost/asio/io_context.hpp>

#include "daemon/output/nmea_output.hpp"
#include "daemon/output/step_outputs.hpp"
#include "daemon/output/serial_sink.hpp"
#include "daemon/output/tcp_server_sink.hpp"
#include "daemon/output/udp_sink.hpp"
#include "drivers/nmea/encoder.hpp"

using namespace navd;

namespace {

std::size_t open_fds() {
  std::size_t n = 0;
  if (DIR* d = ::opendir("/proc/self/fd")) {
    while (::readdir(d)) ++n;
    ::closedir(d);
  }
  return n;
}

/// A few real sentences (HDT with a changing heading so every batch differs).
std::string batch(int k) {
  std::string s;
  for (int i = 0; i < 4; ++i) {
    drivers::nmea::Hdt h;
    h.heading_deg = (k * 4 + i) % 36000 / 100.0;
    s += drivers::nmea::encode(h).text();
  }
  return s;
}

/// Blocking IPv4 socket bound/connected on loopback, with a receive timeout as a hang guard.
int loopback_socket(int type) {
  const int fd = ::socket(AF_INET, type | SOCK_CLOEXEC, 0);
  timeval tv{10, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  return fd;
}

sockaddr_in loopback(std::uint16_t port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  return a;
}

std::uint16_t bound_port(int fd) {
  sockaddr_in a{};
  socklen_t len = sizeof a;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  return ntohs(a.sin_port);
}

TEST(OutputUdpSink, DatagramPerSentenceOnLoopback) {
  const std::size_t fds_before = open_fds();
  {
    const int rx = loopback_socket(SOCK_DGRAM);
    sockaddr_in a = loopback(0);
    ASSERT_EQ(::bind(rx, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
    boost::asio::io_context io;
    std::vector<std::string> logs;
    auto sink = std::make_shared<UdpSink>(io, UdpSinkOptions{"udp-test", "127.0.0.1", bound_port(rx), false},
                                          [&](std::string_view m) { logs.emplace_back(m); });
    sink->send(batch(0));  // not started: dropped and counted
    OutputHealth h0;
    sink->fill(h0);
    EXPECT_EQ(h0.dropped_bytes, batch(0).size());
    EXPECT_FALSE(h0.open);

    sink->start();
    const std::string text = batch(1) + batch(2);
    sink->send(text);
    std::string got;
    for (int i = 0; i < 8; ++i) {
      char buf[256];
      const ssize_t n = ::recv(rx, buf, sizeof buf, 0);
      ASSERT_GT(n, 0) << "datagram " << i << " not received";
      const std::string d(buf, static_cast<std::size_t>(n));
      EXPECT_EQ(count_sentences(d), 1u) << d;  // one sentence per datagram
      got += d;
    }
    EXPECT_EQ(got, text);
    OutputHealth h;
    sink->fill(h);
    EXPECT_EQ(h.sentences, 8u);
    EXPECT_EQ(h.bytes, text.size());
    EXPECT_EQ(h.errors, 0u);
    EXPECT_EQ(h.endpoint, "udp 127.0.0.1:" + std::to_string(bound_port(rx)));
    sink->reopen();
    sink->send(batch(3));
    char buf[256];
    EXPECT_GT(::recv(rx, buf, sizeof buf, 0), 0);
    sink->stop();
    ::close(rx);
  }
  EXPECT_EQ(open_fds(), fds_before);
}

TEST(OutputUdpSink, BadHostIsReportedNotThrown) {
  boost::asio::io_context io;
  int logged = 0;
  auto sink = std::make_shared<UdpSink>(io, UdpSinkOptions{"udp-bad", "no.such.host.invalid", 10110, false},
                                        [&](std::string_view) { ++logged; });
  sink->start();
  sink->send(batch(0));
  OutputHealth h;
  sink->fill(h);
  EXPECT_GE(h.errors, 1u);
  EXPECT_EQ(h.dropped_bytes, batch(0).size());
  EXPECT_GE(logged, 1);
}

/// A test client: a blocking connect, then non-blocking reads into `got`.
struct Client {
  int fd = -1;
  std::string got;
  bool eof = false;
  explicit Client(std::uint16_t port, int rcvbuf = 0) {
    fd = loopback_socket(SOCK_STREAM);
    if (rcvbuf > 0) ::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &rcvbuf, sizeof rcvbuf);
    sockaddr_in a = loopback(port);
    EXPECT_EQ(::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
    ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
  }
  ~Client() { if (fd >= 0) ::close(fd); }
  void drain() {
    char buf[65536];
    for (;;) {
      const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
      if (n > 0) { got.append(buf, static_cast<std::size_t>(n)); continue; }
      if (n == 0 || (errno != EAGAIN && errno != EWOULDBLOCK)) eof = true;
      return;
    }
  }
};

/// Runs the handlers that are ready now.
void poll(boost::asio::io_context& io) {
  io.restart();
  io.poll();
}

/// Runs ready handlers until pred(), or `max_iterations` rounds when given; otherwise until a
/// generous deadline (a hang guard: a loaded machine only takes longer, it never fails here).
template <class P>
bool pump(boost::asio::io_context& io, P pred, int max_iterations = -1) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  for (int i = 0; max_iterations < 0 ? std::chrono::steady_clock::now() < deadline : i < max_iterations; ++i) {
    if (pred()) return true;
    io.restart();
    io.poll();
    if (pred()) return true;
    ::usleep(100);
  }
  return pred();
}

TEST(OutputTcpServerSink, ManyClientsSlowOneDroppedMaxClientsNoLeak) {
  const std::size_t fds_before = open_fds();
  {
    boost::asio::io_context io;
    TcpServerSinkOptions opt;
    opt.name = "tcp-test";
    opt.port = 0;
    opt.max_clients = 6;
    opt.max_client_backlog_bytes = 8192;
    auto sink = std::make_shared<TcpServerSink>(io, opt, [](std::string_view) {});
    sink->start();
    const std::uint16_t port = sink->local_port();
    ASSERT_NE(port, 0);

    std::vector<std::unique_ptr<Client>> clients;
    for (int i = 0; i < 5; ++i) clients.push_back(std::make_unique<Client>(port));
    ASSERT_TRUE(pump(io, [&] { return sink->clients() == 5; }));
    // A client that talks: its input is discarded, it stays connected.
    ASSERT_EQ(::send(clients[0]->fd, "hello\r\n", 7, 0), 7);

    std::string sent;
    for (int k = 0; k < 50; ++k) {
      sent += batch(k);
      sink->send(batch(k));
      poll(io);
    }
    ASSERT_TRUE(pump(io, [&] {
      bool all = true;
      for (auto& c : clients) { c->drain(); all = all && c->got.size() >= sent.size(); }
      return all;
    }));
    for (auto& c : clients) EXPECT_EQ(c->got, sent);

    // A sixth client that never reads (small receive buffer) and a seventh beyond max_clients.
    Client slow(port, 4096);
    ASSERT_TRUE(pump(io, [&] { return sink->clients() == 6; }));
    Client extra(port);
    ASSERT_TRUE(pump(io, [&] { extra.drain(); return extra.eof; })) << "client beyond max_clients not closed";
    OutputHealth h1;
    sink->fill(h1);
    EXPECT_EQ(h1.rejected_clients, 1u);
    EXPECT_EQ(h1.clients, 6u);

    // Keep sending while the five read: the slow one falls behind and is dropped.
    const std::size_t mark = sent.size();
    int k = 50;
    for (; k < 20000 && sink->clients() == 6; ++k) {
      sent += batch(k);
      sink->send(batch(k));
      poll(io);
      for (auto& c : clients) c->drain();
    }
    EXPECT_EQ(sink->clients(), 5u) << "the client that never reads was not dropped after " << sent.size() - mark
                                   << " bytes";
    for (int j = 0; j < 20; ++j, ++k) {  // the others keep receiving after the drop
      sent += batch(k);
      sink->send(batch(k));
    }
    ASSERT_TRUE(pump(io, [&] {
      bool all = true;
      for (auto& c : clients) { c->drain(); all = all && c->got.size() >= sent.size(); }
      return all;
    }));
    for (auto& c : clients) EXPECT_TRUE(c->got == sent) << "a reading client lost bytes";
    // The slow client got a prefix of the stream from when it connected, then the close.
    ASSERT_TRUE(pump(io, [&] { slow.drain(); return slow.eof; }));
    EXPECT_GT(slow.got.size(), 0u);
    EXPECT_EQ(sent.compare(mark, slow.got.size(), slow.got), 0);
    EXPECT_LT(slow.got.size(), sent.size() - mark);

    // A client that disconnects is removed (EOF seen by the server).
    ::close(clients[4]->fd);
    clients[4]->fd = -1;
    ASSERT_TRUE(pump(io, [&] { return sink->clients() == 4; }));

    OutputHealth h;
    sink->fill(h);
    EXPECT_EQ(h.dropped_clients, 1u);
    EXPECT_EQ(h.rejected_clients, 1u);
    EXPECT_EQ(h.clients, 4u);
    EXPECT_TRUE(h.open);
    EXPECT_EQ(h.sentences, static_cast<std::uint64_t>(k) * 4);
    sink->stop();
    poll(io);
    clients.clear();
  }
  EXPECT_EQ(open_fds(), fds_before);
}

TEST(OutputSerialSink, WritesToPtyAndSurvivesMissingDevice) {
  const std::size_t fds_before = open_fds();
  {
    int master = -1, slave = -1;
    char name[256];
    ASSERT_EQ(::openpty(&master, &slave, name, nullptr, nullptr), 0);
    termios tio{};
    ::tcgetattr(slave, &tio);
    ::cfmakeraw(&tio);
    ::tcsetattr(slave, TCSANOW, &tio);
    ::fcntl(master, F_SETFL, ::fcntl(master, F_GETFL) | O_NONBLOCK);
    boost::asio::io_context io;
    SerialSinkOptions so;
    so.device = name;
    so.baud = 115200;
    auto sink = std::make_shared<SerialSink>(io, so, [](std::string_view) {});
    sink->start();
    ASSERT_TRUE(sink->is_open());
    const std::string text = batch(7) + batch(8);
    sink->send(batch(7));
    sink->send(batch(8));
    std::string got;
    ASSERT_TRUE(pump(io, [&] {
      char buf[1024];
      const ssize_t n = ::read(master, buf, sizeof buf);
      if (n > 0) got.append(buf, static_cast<std::size_t>(n));
      return got.size() >= text.size();
    }));
    EXPECT_EQ(got, text);
    sink->reopen();
    EXPECT_TRUE(sink->is_open());
    sink->stop();
    poll(io);

    SerialSinkOptions missing;
    missing.device = "/nonexistent/ttyNMEA";
    missing.backoff = {std::chrono::milliseconds(1), std::chrono::milliseconds(2)};
    auto bad = std::make_shared<SerialSink>(io, missing, [](std::string_view) {});
    bad->start();
    bad->send(batch(1));
    pump(io, [] { return false; }, 20);  // a few reopen attempts
    OutputHealth h;
    bad->fill(h);
    EXPECT_FALSE(h.open);
    EXPECT_GE(h.errors, 1u);
    EXPECT_EQ(h.dropped_bytes, batch(1).size());
    bad->stop();
    poll(io);
    ::close(master);
    ::close(slave);
  }
  EXPECT_EQ(open_fds(), fds_before);
}

TEST(OutputNmeaOutput, FactoryComposesAndSendsOverUdp) {
  const int rx = loopback_socket(SOCK_DGRAM);
  sockaddr_in a = loopback(0);
  ASSERT_EQ(::bind(rx, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
  boost::asio::io_context io;
  NmeaOutputOptions o;
  o.name = "bridge";
  o.sink = NmeaSinkKind::udp;
  o.port = bound_port(rx);
  o.sentences = {{"HDT", 10.0, "HE"}};
  auto out = make_nmea_output(io, o, {});
  out->start();
  StepOutputs steps({o});
  NavSnapshot s;
  s.mode = NavMode::dead_reckoning;
  s.solution.phase = nav::AlignPhase::Navigating;
  s.solution.rpy_rad = nav::Vec3(0, 0, M_PI / 2);
  for (int k = 0; k <= 10; ++k) {  // 0.1 s at 100 Hz: sets the slots, then one HDT at 0.1 s
    s.solution.t.ns = 1'000'000'000LL + k * 10'000'000LL;
    steps.compose(s, std::nullopt, s.solution.t.ns, [&](std::size_t, const NmeaBatch& b) { out->send(b.text, b.refused); });
  }
  char buf[128];
  const ssize_t n = ::recv(rx, buf, sizeof buf, 0);
  ASSERT_GT(n, 0);
  EXPECT_EQ(std::string(buf, static_cast<std::size_t>(n)).substr(0, 13), "$HEHDT,090.00");
  const OutputHealth h = out->health();
  EXPECT_EQ(h.name, "bridge");
  EXPECT_EQ(h.sentences, 1u);
  EXPECT_EQ(h.sink, NmeaSinkKind::udp);
  o.sentences = {{"XYZ", 1.0, "IN"}};
  EXPECT_THROW(make_nmea_output(io, o, {}), std::invalid_argument);
  ::close(rx);
}

}  // namespace
