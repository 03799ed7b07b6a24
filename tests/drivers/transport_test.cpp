// SPDX-License-Identifier: Apache-2.0
// Transport tests on real pseudo-terminals (socat) and loopback TCP/UDP:
// odd chunk sizes arrive intact, stamps are monotonic, readers survive the far
// end going away and coming back. Every wait is bounded.
#include <gtest/gtest.h>

#include <atomic>
#include <boost/asio.hpp>
#include <chrono>
#include <thread>

#include "drivers/kvh/kvh_encoder.hpp"
#include "drivers/kvh/kvh_parser.hpp"
#include "drivers/transport/backoff.hpp"
#include "drivers/transport/rate_limited_log.hpp"
#include "drivers/transport/serial_port_opener.hpp"
#include "drivers/transport/serial_transport.hpp"
#include "drivers/transport/tcp_client_transport.hpp"
#include "drivers/transport/udp_receiver_transport.hpp"
#include "io_test_util.hpp"
#include "kvh_test_util.hpp"
#include "socat_pty.hpp"

using namespace drivers;
using namespace drivers::kvh;
using namespace std::chrono_literals;
namespace asio = boost::asio;
using kvh_test::Recorder;

namespace {

constexpr BackoffOptions kFastBackoff{20ms, 200ms};

using io_test::run_until;

std::vector<std::uint8_t> kvh_stream(int first_seq, int n) {
  std::vector<std::uint8_t> s;
  for (int i = 0; i < n; ++i)
    kvh_test::append(s, kvh_test::encode(kvh_test::make_raw(KvhFormat::A, static_cast<std::uint8_t>((first_seq + i) & 0x7F))));
  return s;
}

// Writes `bytes` to fd in odd-sized pieces with short pauses.
void write_odd_chunks(int fd, const std::vector<std::uint8_t>& bytes) {
  static constexpr std::size_t kSizes[] = {1, 3, 7, 13, 29, 64, 5, 36, 2};
  std::size_t i = 0, k = 0;
  while (i < bytes.size()) {
    const std::size_t n = std::min(kSizes[k++ % std::size(kSizes)], bytes.size() - i);
    const ssize_t w = ::write(fd, bytes.data() + i, n);
    if (w <= 0) return;
    i += static_cast<std::size_t>(w);
    if (k % 4 == 0) std::this_thread::sleep_for(1ms);
  }
}

// Collects parsed KVH samples and chunk stamps from a transport.
struct Collector {
  KvhParser parser;
  Recorder sink;
  std::vector<MonoTimeNs> stamps;
  std::vector<std::string> logs;
  /// At each on_open: its count and how many samples had arrived before it.
  std::vector<std::pair<std::uint64_t, std::size_t>> opens;
  TransportHooks hooks() {
    TransportHooks h;
    h.on_open = [this](std::uint64_t n) { opens.emplace_back(n, sink.samples.size()); };
    h.sink = [this](const RxChunk& c) {
      stamps.push_back(c.t_rx_ns);
      parser.feed(c, sink);
    };
    h.log = [this](std::string_view m) { logs.emplace_back(m); };
    return h;
  }
  void expect_in_order(int first_seq) const {
    for (std::size_t i = 0; i < sink.samples.size(); ++i)
      ASSERT_EQ(sink.samples[i].raw.seq, (first_seq + static_cast<int>(i)) & 0x7F) << i;
    EXPECT_EQ(parser.stats().rejects.count(RejectReason::bad_checksum), 0u);
    for (std::size_t i = 1; i < stamps.size(); ++i) EXPECT_LE(stamps[i - 1], stamps[i]);
  }
};

}  // namespace

TEST(Backoff, DoublesAndCapsAndResets) {
  Backoff b({10ms, 50ms});
  EXPECT_EQ(b.next(), 10ms);
  EXPECT_EQ(b.next(), 20ms);
  EXPECT_EQ(b.next(), 40ms);
  EXPECT_EQ(b.next(), 50ms);
  EXPECT_EQ(b.next(), 50ms);
  b.reset();
  EXPECT_EQ(b.next(), 10ms);
}

TEST(RateLimitedLog, SuppressesRepeatsWithinInterval) {
  std::vector<std::string> out;
  MonoTimeNs now = 0;
  RateLimitedLog log([&](std::string_view m) { out.emplace_back(m); }, [&] { return now; }, 1000ms);
  log("a");
  now += 100'000'000;
  log("a");
  log("a");
  log("b");
  now += 2'000'000'000;
  log("b");
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0], "a");
  EXPECT_EQ(out[1], "b");
  EXPECT_EQ(log.suppressed(), 2u);
}

TEST(SerialTransport, OddChunksArriveIntactWithMonotonicStamps) {
  transport_test::SocatPty pty;
  ASSERT_TRUE(pty.ok()) << "socat did not start";
  asio::io_context io;
  Collector c;
  const MonoTimeNs t0 = mono_now_ns();
  auto port = std::make_shared<SerialTransport>(io, SerialOptions{"imu", pty.a(), 921600, kFastBackoff}, c.hooks());
  port->start();
  ASSERT_TRUE(port->is_open()) << (c.logs.empty() ? "" : c.logs.back());
  const auto bytes = kvh_stream(100, 300);
  std::atomic<bool> received{false};
  std::thread writer([&] {
    const int fd = transport_test::open_raw(pty.b());
    if (fd < 0) return;
    write_odd_chunks(fd, bytes);
    // Kept open until everything arrived: a close before socat drained would lose the tail.
    const auto deadline = std::chrono::steady_clock::now() + 30s;
    while (!received.load() && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(5ms);
    close(fd);
  });
  const bool got = run_until(io, [&] { return c.sink.samples.size() >= 300; }, 30s);
  received = true;
  writer.join();
  port->stop();
  io.restart();
  io.run_for(20ms);
  ASSERT_TRUE(got) << "received " << c.sink.samples.size();
  c.expect_in_order(100);
  EXPECT_GE(c.stamps.front(), t0);
  EXPECT_LE(c.stamps.back(), mono_now_ns());
  EXPECT_EQ(port->stats().bytes, bytes.size());
}

TEST(SerialPortOpener, SaysWhichStepFailedAndLeavesThePortClosed) {
  asio::io_context io;
  SerialPortOpener missing(io, "/dev/navd-no-such-tty", 9600, kFastBackoff);
  const auto f = missing.open();
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->what, "open /dev/navd-no-such-tty");
  EXPECT_TRUE(f->ec);
  EXPECT_FALSE(missing.is_open());
  // /dev/null exists but is no tty (Asio already fails it while opening: it makes the tty raw).
  SerialPortOpener not_a_tty(io, "/dev/null", 9600, kFastBackoff);
  const auto g = not_a_tty.open();
  ASSERT_TRUE(g.has_value());
  EXPECT_NE(g->what.find("/dev/null"), std::string::npos) << g->what;
  EXPECT_FALSE(not_a_tty.is_open());
}

TEST(SerialPortOpener, RetriesAfterTheBackoffUnlessStopped) {
  asio::io_context io;
  transport_test::SocatPty pty;
  ASSERT_TRUE(pty.ok());
  SerialPortOpener opener(io, pty.a(), 115200, kFastBackoff);
  ASSERT_FALSE(opener.open().has_value());
  EXPECT_TRUE(opener.is_open());
  bool retried = false;
  opener.close_and_retry([&] { retried = true; });
  EXPECT_FALSE(opener.is_open());
  run_until(io, [&] { return retried; }, 30s);
  EXPECT_TRUE(retried);
  EXPECT_FALSE(opener.open().has_value());
  EXPECT_TRUE(opener.is_open());

  bool fired = false;
  opener.close_and_retry([&] { fired = true; });
  opener.stop();
  io.restart();
  io.run_for(100ms);  // well past the 20 ms back-off: a stopped retry never fires
  EXPECT_FALSE(fired);
}

TEST(SerialTransport, MissingDeviceIsRetriedNotFatal) {
  asio::io_context io;
  Collector c;
  auto port = std::make_shared<SerialTransport>(io, SerialOptions{"imu", "/dev/navd-no-such-tty", 921600, {5ms, 10ms}},
                                                c.hooks());
  port->start();
  EXPECT_FALSE(port->is_open());
  run_until(io, [&] { return port->stats().failures >= 4; }, 30s);
  EXPECT_GE(port->stats().failures, 4u);
  ASSERT_FALSE(c.logs.empty());
  EXPECT_NE(c.logs.front().find("/dev/navd-no-such-tty"), std::string::npos);
  EXPECT_LT(c.logs.size(), port->stats().failures);  // rate-limited
  port->stop();
}

TEST(SerialTransport, SurvivesFarEndClosingAndReopening) {
  const std::string base = "/tmp/navd-test-serial-" + std::to_string(getpid());
  const std::string la = base + "-a", lb = base + "-b";
  asio::io_context io;
  Collector c;
  std::shared_ptr<SerialTransport> port;
  {
    transport_test::SocatPty p1(la, lb);
    ASSERT_TRUE(p1.ok());
    port = std::make_shared<SerialTransport>(io, SerialOptions{"imu", la, 921600, kFastBackoff}, c.hooks());
    port->start();
    ASSERT_TRUE(port->is_open());
    const int fd = transport_test::open_raw(lb);
    ASSERT_GE(fd, 0);
    write_odd_chunks(fd, kvh_stream(0, 50));
    ASSERT_TRUE(run_until(io, [&] { return c.sink.samples.size() >= 50; }, 30s));
    close(fd);
    p1.kill_now();  // the "USB adapter" goes away
    ASSERT_TRUE(run_until(io, [&] { return port->stats().failures >= 2; }, 30s));  // read error + failed reopen
    EXPECT_FALSE(port->is_open());
  }
  transport_test::SocatPty p2(la, lb);  // ... and comes back under the same name
  ASSERT_TRUE(p2.ok());
  ASSERT_TRUE(run_until(io, [&] { return port->stats().opens >= 2; }, 30s)) << "did not reopen";
  const int fd = transport_test::open_raw(lb);
  ASSERT_GE(fd, 0);
  write_odd_chunks(fd, kvh_stream(50, 50));
  const bool got = run_until(io, [&] { return c.sink.samples.size() >= 100; }, 30s);
  close(fd);
  port->stop();
  ASSERT_TRUE(got) << "received " << c.sink.samples.size();
  c.expect_in_order(0);
  // The reopen is told at once: after the first device's 50 samples, before the second's.
  ASSERT_GE(c.opens.size(), 2u);
  EXPECT_EQ(c.opens[0], (std::pair<std::uint64_t, std::size_t>{1, 0}));
  EXPECT_EQ(c.opens.back().second, 50u);
}

// Loopback TCP server in its own thread: serves `phases` connections on one
// port, closing the listener between them (the server "goes away").
class TcpTestServer {
 public:
  TcpTestServer() : acceptor_(io_, {asio::ip::make_address("127.0.0.1"), 0}) {
    port_ = acceptor_.local_endpoint().port();
  }
  std::uint16_t port() const { return port_; }

  // Accepts one client (bounded wait), reads `expect_rx` bytes, writes `tx` in odd pieces, closes.
  bool serve_once(const std::vector<std::uint8_t>& tx, std::size_t expect_rx, std::string* rx) {
    if (!acceptor_.is_open()) {
      acceptor_.open(asio::ip::tcp::v4());
      acceptor_.set_option(asio::socket_base::reuse_address(true));
      acceptor_.bind({asio::ip::make_address("127.0.0.1"), port_});
      acceptor_.listen();
    }
    acceptor_.non_blocking(true);
    asio::ip::tcp::socket s(io_);
    const auto deadline = std::chrono::steady_clock::now() + 30s;
    boost::system::error_code ec;
    for (;;) {
      acceptor_.accept(s, ec);
      if (!ec) break;
      if (std::chrono::steady_clock::now() > deadline) return false;
      std::this_thread::sleep_for(2ms);
    }
    // The client's command arrives when its io loop runs: a generous bound, only a hang reaches it.
    timeval tv{30, 0};
    setsockopt(s.native_handle(), SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    if (expect_rx) {
      std::string buf(expect_rx, '\0');
      asio::read(s, asio::buffer(buf), ec);
      if (rx) *rx = buf;
    }
    write_odd_chunks(s.native_handle(), tx);
    std::this_thread::sleep_for(50ms);
    s.close();
    acceptor_.close();  // nobody listens until the next serve_once
    return true;
  }

 private:
  asio::io_context io_;
  asio::ip::tcp::acceptor acceptor_;
  std::uint16_t port_ = 0;
};

TEST(TcpClientTransport, ReconnectsWhenServerClosesAndComesBack) {
  TcpTestServer server;
  std::atomic<int> phase{0};
  std::string got_cmd;
  std::atomic<bool> served1{false}, served2{false};
  std::thread st([&] {
    served1 = server.serve_once(kvh_stream(0, 40), 6, &got_cmd);
    while (phase.load() == 0) std::this_thread::sleep_for(2ms);  // client notices the loss
    std::this_thread::sleep_for(100ms);                           // refused connects meanwhile
    served2 = server.serve_once(kvh_stream(40, 40), 0, nullptr);
  });
  asio::io_context io;
  Collector c;
  auto tcp = std::make_shared<TcpClientTransport>(
      io, TcpClientOptions{"dvl", "127.0.0.1", std::to_string(server.port()), 1000ms, kFastBackoff}, c.hooks());
  tcp->start();
  bool sent = false;
  const bool got1 = run_until(io, [&] {
    if (!sent && tcp->is_connected()) sent = tcp->send("hello\n");
    return c.sink.samples.size() >= 40 && tcp->stats().failures >= 1;
  }, 30s);
  phase = 1;
  const bool got2 = got1 && run_until(io, [&] { return c.sink.samples.size() >= 80; }, 30s);
  tcp->stop();
  st.join();
  ASSERT_TRUE(got1) << c.sink.samples.size();
  ASSERT_TRUE(got2) << c.sink.samples.size();
  EXPECT_TRUE(served1);
  EXPECT_TRUE(served2);
  EXPECT_EQ(got_cmd, "hello\n");
  EXPECT_GE(tcp->stats().opens, 2u);
  c.expect_in_order(0);
  // The reopen is told at once, before any byte of the new connection: after the first
  // connection's 40 samples, before the second's.
  ASSERT_GE(c.opens.size(), 2u);
  EXPECT_EQ(c.opens[0], (std::pair<std::uint64_t, std::size_t>{1, 0}));
  EXPECT_EQ(c.opens[1], (std::pair<std::uint64_t, std::size_t>{2, 40}));
}

TEST(TcpClientTransport, RefusedConnectIsRetried) {
  std::uint16_t port;
  {
    asio::io_context tmp;
    asio::ip::tcp::acceptor a(tmp, {asio::ip::make_address("127.0.0.1"), 0});
    port = a.local_endpoint().port();
  }  // closed: connects are refused
  asio::io_context io;
  Collector c;
  auto tcp = std::make_shared<TcpClientTransport>(
      io, TcpClientOptions{"x", "127.0.0.1", std::to_string(port), 500ms, {5ms, 10ms}}, c.hooks());
  tcp->start();
  EXPECT_TRUE(run_until(io, [&] { return tcp->stats().failures >= 3; }, 30s));
  EXPECT_FALSE(tcp->is_connected());
  EXPECT_FALSE(c.logs.empty());
  tcp->stop();
  io.restart();
  io.run_for(20ms);
}

TEST(UdpReceiverTransport, EachDatagramIsOneChunk) {
  asio::io_context io;
  std::vector<std::vector<std::uint8_t>> chunks;
  Collector c;
  TransportHooks h = c.hooks();
  auto inner = h.sink;
  h.sink = [&](const RxChunk& ch) {
    chunks.emplace_back(ch.bytes.begin(), ch.bytes.end());
    inner(ch);
  };
  auto udp = std::make_shared<UdpReceiverTransport>(io, UdpReceiverOptions{"udp", "127.0.0.1", 0, kFastBackoff}, h);
  udp->start();
  ASSERT_NE(udp->local_port(), 0);
  asio::ip::udp::socket tx(io, asio::ip::udp::v4());
  const asio::ip::udp::endpoint to(asio::ip::make_address("127.0.0.1"), udp->local_port());
  const auto bytes = kvh_stream(7, 20);
  std::vector<std::size_t> sizes;
  for (std::size_t i = 0, k = 0; i < bytes.size(); ++k) {  // frames split across datagrams
    const std::size_t n = std::min<std::size_t>(1 + (k * 17) % 61, bytes.size() - i);
    tx.send_to(asio::buffer(bytes.data() + i, n), to);
    sizes.push_back(n);
    i += n;
  }
  ASSERT_TRUE(run_until(io, [&] { return chunks.size() >= sizes.size(); }, 30s));
  for (std::size_t k = 0; k < sizes.size(); ++k) EXPECT_EQ(chunks[k].size(), sizes[k]);
  EXPECT_EQ(c.sink.samples.size(), 20u);
  c.expect_in_order(7);
  udp->stop();
}

TEST(UdpReceiverTransport, BadBindAddressIsRetriedNotFatal) {
  asio::io_context io;
  Collector c;
  auto udp = std::make_shared<UdpReceiverTransport>(io, UdpReceiverOptions{"udp", "not-an-address", 0, {5ms, 10ms}},
                                                    c.hooks());
  udp->start();
  EXPECT_TRUE(run_until(io, [&] { return udp->stats().failures >= 3; }, 30s));
  EXPECT_EQ(udp->local_port(), 0);
  udp->stop();
}

TEST(UdpReceiverTransport, InjectedClockStampsEachChunkOnce) {
  asio::io_context io;
  int clock_calls = 0;
  std::vector<MonoTimeNs> stamps;
  TransportHooks h;
  h.clock = [&] { return 1000 + clock_calls++; };
  h.sink = [&](const RxChunk& c) { stamps.push_back(c.t_rx_ns); };
  auto udp = std::make_shared<UdpReceiverTransport>(io, UdpReceiverOptions{"udp", "127.0.0.1", 0, kFastBackoff}, h);
  udp->start();
  asio::ip::udp::socket tx(io, asio::ip::udp::v4());
  const asio::ip::udp::endpoint to(asio::ip::make_address("127.0.0.1"), udp->local_port());
  for (int i = 0; i < 3; ++i) tx.send_to(asio::buffer("abc", 3), to);
  ASSERT_TRUE(run_until(io, [&] { return stamps.size() >= 3; }, 30s));
  EXPECT_EQ(stamps, (std::vector<MonoTimeNs>{1000, 1001, 1002}));  // one clock read per completion
  udp->stop();
}
