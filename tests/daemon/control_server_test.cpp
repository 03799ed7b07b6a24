// SPDX-License-Identifier: Apache-2.0
// The control socket server against a fake handler, over a real Unix socket in a private
// directory: every command, bad input, limits, a connect flood (no leaked fd) and a slow
// subscriber that is dropped while another keeps receiving.
#include <dirent.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstring>
#include <fstream>

#include <gtest/gtest.h>

#include "control_test_util.hpp"
#include "daemon/control/line_buffer.hpp"
#include "daemon/control/peer_credentials.hpp"
#include "protocol/client.hpp"
#include "protocol/json_reader.hpp"
#include "protocol/status_json.hpp"

namespace navd {
namespace {

using namespace std::chrono_literals;
using protocol::Client;
using protocol::Command;
using protocol::Request;

Client connect_to(const test::ServerFixture& f) {
  protocol::Result<Client> c = Client::connect(f.socket_path(), 5s);
  EXPECT_TRUE(c.ok()) << c.error();
  return std::move(c).value();
}

Request request_of(Command cmd) {
  Request r;
  r.cmd = cmd;
  return r;
}

/// The next reply on the connection (telemetry skipped).
protocol::Reply next_reply(Client& c) {
  for (;;) {
    protocol::Result<std::string> line = c.read_line(5s);
    if (!line) {
      ADD_FAILURE() << line.error();
      return protocol::error_reply(std::nullopt, line.error());
    }
    protocol::Result<protocol::ServerMessage> m = protocol::parse_server_line(line.value());
    EXPECT_TRUE(m.ok()) << m.error();
    if (m && m->type == protocol::ServerMessage::Type::reply) return m->reply;
  }
}

std::size_t open_fds() {
  std::size_t n = 0;
  DIR* d = ::opendir("/proc/self/fd");
  if (d == nullptr) return 0;
  while (::readdir(d) != nullptr) ++n;
  ::closedir(d);
  return n;
}

TEST(ControlLineBuffer, SplitsLinesAndFlagsOversize) {
  LineBuffer b(8);
  b.append("abc\r\nde");
  EXPECT_EQ(b.next_line(), "abc");
  EXPECT_FALSE(b.next_line());
  b.append("f\n");
  EXPECT_EQ(b.next_line(), "def");
  EXPECT_FALSE(b.oversize());
  b.append("123456789");
  EXPECT_FALSE(b.next_line());
  EXPECT_TRUE(b.oversize());
}

TEST(ControlServer, StartsWithModeAndRemovesAStaleSocket) {
  test::TempDir dir;
  boost::asio::io_context io;
  test::FakeHandler handler(io);
  ControlOptions opt;
  opt.socket_path = dir.path() + "/navd.sock";
  opt.group = "root";
  {
    ControlServer first(io, opt, handler);
    ASSERT_TRUE(first.start().ok);
    // A second server must not steal the socket of a live one.
    ControlServer second(io, opt, handler);
    ControlStartResult r = second.start();
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("another process"), std::string::npos) << r.error;
  }
  // A socket file left by a dead process: removed and replaced.
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  std::strcpy(addr.sun_path, opt.socket_path.c_str());
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)), 0);
  ::close(fd);
  ControlServer third(io, opt, handler);
  ControlStartResult r = third.start();
  ASSERT_TRUE(r.ok) << r.error;
  struct stat st {};
  ASSERT_EQ(::stat(opt.socket_path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0660u);
  third.stop();
  EXPECT_NE(::stat(opt.socket_path.c_str(), &st), 0) << "stop() removes the socket file";

  // Not a socket: left alone, refused.
  { std::ofstream(opt.socket_path) << "precious"; }
  ControlServer fourth(io, opt, handler);
  r = fourth.start();
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("not a socket"), std::string::npos) << r.error;
}

TEST(ControlServer, MissingGroupIsAWarningNotAFailure) {
  test::TempDir dir;
  boost::asio::io_context io;
  test::FakeHandler handler(io);
  ControlOptions opt;
  opt.socket_path = dir.path() + "/navd.sock";
  opt.group = "no_such_group_navd_test";
  ControlServer server(io, opt, handler);
  ControlStartResult r = server.start();
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("does not exist"), std::string::npos);
}

TEST(ControlServer, AnswersEveryCommand) {
  test::ServerFixture f;
  ASSERT_TRUE(f.start_result.ok) << f.start_result.error;
  Client c = connect_to(f);

  protocol::Result<protocol::Reply> status = c.call(request_of(Command::status), 5s);
  ASSERT_TRUE(status.ok()) << status.error();
  ASSERT_TRUE(status->ok);
  protocol::Result<protocol::Status> s = protocol::parse_status(status->result);
  ASSERT_TRUE(s.ok()) << s.error();
  EXPECT_EQ(s.value(), test::full_status());

  protocol::Result<protocol::Reply> history = c.call(request_of(Command::history), 5s);
  ASSERT_TRUE(history.ok() && history->ok);
  protocol::Result<protocol::History> h = protocol::parse_history(history->result);
  ASSERT_TRUE(h.ok()) << h.error();
  EXPECT_EQ(h.value(), test::small_history());

  for (Command cmd : {Command::subscribe, Command::unsubscribe, Command::calibration_start, Command::calibration_abort,
                      Command::calibration_reject, Command::alignment_restart, Command::record_start, Command::record_stop}) {
    protocol::Result<protocol::Reply> r = c.call(request_of(cmd), 5s);
    ASSERT_TRUE(r.ok()) << r.error();
    EXPECT_TRUE(r->ok) << protocol::to_string(cmd) << ": " << r->error;
  }

  Request accept = request_of(Command::calibration_accept);
  protocol::Result<protocol::Reply> refused = c.call(accept, 5s);
  ASSERT_TRUE(refused.ok());
  EXPECT_FALSE(refused->ok);
  EXPECT_EQ(refused->error, "not converged: sigma_above_threshold");
  accept.accept = {{false, false, true, true}, true};
  protocol::Result<protocol::Reply> forced = c.call(accept, 5s);
  ASSERT_TRUE(forced.ok());
  EXPECT_TRUE(forced->ok);

  Request set = request_of(Command::calibration_set_stored);
  set.set_stored.calibration = {{0.5, 1.0, -1.5}, 0.002};
  protocol::Result<protocol::Reply> set_reply = c.call(set, 5s);
  ASSERT_TRUE(set_reply.ok() && set_reply->ok);

  const std::vector<Request> seen = f.handler.seen();
  ASSERT_EQ(seen.size(), 9u) << "status, history, subscribe and unsubscribe stay in the server";
  EXPECT_EQ(seen[0].cmd, Command::calibration_start);
  EXPECT_EQ(seen[7].accept.only, (std::array<bool, 4>{false, false, true, true}));
  EXPECT_TRUE(seen[7].accept.force);
  EXPECT_EQ(seen[8].set_stored.calibration, set.set_stored.calibration);
  EXPECT_EQ(f.counters().requests, 13u);
}

TEST(ControlServer, MalformedAndUnknownRequestsGetErrorsAndTheConnectionStays) {
  test::ServerFixture f;
  Client c = connect_to(f);
  ASSERT_TRUE(c.send_line("{this is not json\n", 5s).ok());
  protocol::Reply r = next_reply(c);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error, "malformed JSON");
  EXPECT_FALSE(r.id);

  ASSERT_TRUE(c.send_line(R"({"protocol":"navd.v1","id":77,"cmd":"launch"})" "\n", 5s).ok());
  r = next_reply(c);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.id, 77);
  EXPECT_EQ(r.error, "unknown command \"launch\"");

  ASSERT_TRUE(c.send_line("\n   \n[]\n", 5s).ok());
  r = next_reply(c);
  EXPECT_FALSE(r.ok) << "blank lines are skipped, the array is invalid";

  protocol::Result<protocol::Reply> ok = c.call(request_of(Command::status), 5s);
  ASSERT_TRUE(ok.ok()) << ok.error();
  EXPECT_TRUE(ok->ok);
  const ControlCounters n = f.counters();
  EXPECT_EQ(n.malformed, 1u);
  EXPECT_EQ(n.unknown_commands, 1u);
  EXPECT_EQ(n.invalid, 1u);
}

TEST(ControlServer, AnOverlongLineIsAnsweredAndClosed) {
  test::ServerFixture f;
  Client c = connect_to(f);
  std::string line = R"({"protocol":"navd.v1","id":1,"cmd":"status","pad":")";
  line += std::string(70 * 1024, 'x');
  line += "\"}\n";
  ASSERT_TRUE(c.send_line(line, 5s).ok());
  protocol::Reply r = next_reply(c);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("longer than 65536 bytes"), std::string::npos) << r.error;
  protocol::Result<std::string> after = c.read_line(5s);
  ASSERT_FALSE(after.ok());
  EXPECT_EQ(after.error(), "navd closed the connection");
  EXPECT_EQ(f.counters().oversize, 1u);
}

TEST(ControlServer, AFloodOfConnectsLeaksNoDescriptor) {
  test::ServerFixture f;
  {  // warm up: the first connection may allocate lazily
    Client c = connect_to(f);
    ASSERT_TRUE(c.call(request_of(Command::status), 5s).ok());
  }
  ASSERT_TRUE(f.wait_until([](const ControlServer& s) { return s.counters().disconnects == 1; }));
  const std::size_t baseline = open_fds();
  for (int i = 0; i < 200; ++i) {
    Client c = connect_to(f);
    if (i % 2 == 0) (void)c.send_line(R"({"protocol":"navd.v1","id":1,"cmd":"status"})" "\n", 5s);
  }
  ASSERT_TRUE(f.wait_until([](const ControlServer& s) { return s.counters().disconnects == 201 && s.clients() == 0; }))
      << "disconnects " << f.counters().disconnects;
  EXPECT_EQ(open_fds(), baseline);
  EXPECT_EQ(f.counters().connects, 201u);
}

TEST(ControlServer, TooManyClientsAreToldAndClosed) {
  ControlOptions opt;
  opt.max_clients = 2;
  test::ServerFixture f(opt);
  Client a = connect_to(f), b = connect_to(f);
  ASSERT_TRUE(a.call(request_of(Command::status), 5s).ok());
  ASSERT_TRUE(b.call(request_of(Command::status), 5s).ok());
  Client extra = connect_to(f);
  protocol::Reply r = next_reply(extra);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error, "too many clients (2)");
  EXPECT_FALSE(extra.read_line(5s).ok());
  EXPECT_EQ(f.counters().refused, 1u);
  ASSERT_TRUE(a.call(request_of(Command::status), 5s).ok()) << "the others are unaffected";
}

TEST(ControlServer, ASubscriberThatDoesNotReadIsDroppedTheOtherKeepsReceiving) {
  ControlOptions opt;
  opt.max_client_backlog_bytes = 64 * 1024;
  test::ServerFixture f(opt);
  Client slow = connect_to(f), reader = connect_to(f);
  Request sub = request_of(Command::subscribe);
  ASSERT_TRUE(slow.call(sub, 5s).ok());
  ASSERT_TRUE(reader.call(sub, 5s).ok());
  const protocol::Status status = test::full_status();
  // The kernel buffers some hundreds of kB for the silent client before our backlog grows; a
  // few thousand lines of ~3 kB are far beyond both.
  bool dropped = false;
  for (int i = 0; i < 20000 && !dropped; ++i) {
    f.run_on_io([&] { f.server->publish_telemetry(status); });
    protocol::Result<std::string> line = reader.read_line(5s);
    ASSERT_TRUE(line.ok()) << "line " << i << ": " << line.error();
    dropped = f.counters().dropped_subscribers == 1;
  }
  ASSERT_TRUE(dropped);
  EXPECT_EQ(f.run_on_io([&] { return f.server->subscribers(); }), 1u);
  f.run_on_io([&] { f.server->publish_telemetry(status); });
  protocol::Result<std::string> line = reader.read_line(5s);
  ASSERT_TRUE(line.ok());
  protocol::Result<protocol::ServerMessage> m = protocol::parse_server_line(line.value());
  ASSERT_TRUE(m.ok()) << m.error();
  EXPECT_EQ(m->type, protocol::ServerMessage::Type::telemetry);
  // The slow one sees what the kernel had buffered, then the end.
  protocol::Result<std::string> tail = slow.read_line(5s);
  while (tail.ok()) tail = slow.read_line(5s);
  EXPECT_EQ(tail.error(), "navd closed the connection");
}

TEST(ControlServer, ARepliesAfterTheClientLeftAreDiscarded) {
  test::ServerFixture f;
  f.handler.silent = true;
  {
    Client c = connect_to(f);
    ASSERT_TRUE(c.send_line(protocol::request_line(request_of(Command::calibration_start)), 5s).ok());
    ASSERT_TRUE(f.wait_until([&](const ControlServer&) { return f.handler.seen().size() == 1; }));
  }
  ASSERT_TRUE(f.wait_until([](const ControlServer& s) { return s.clients() == 0; }));
}

TEST(ControlPermission, RootOwnUidAndGroupMembersMayCommand) {
  CommandPermission p("daemon");
  const std::optional<gid_t> daemon_gid = lookup_group("daemon");
  if (!daemon_gid) GTEST_SKIP() << "no group 'daemon' on this machine";
  PeerInfo stranger{0, 65534, 65534, true, false, "", {}};
  p.decide(stranger);
  EXPECT_FALSE(stranger.may_command);
  EXPECT_EQ(stranger.refusal, "permission denied: uid 65534 is not in group daemon");
  PeerInfo member{0, 65534, *daemon_gid, true, false, "", {}};
  p.decide(member);
  EXPECT_TRUE(member.may_command);
  PeerInfo root{0, 0, 0, true, false, "", {}};
  p.decide(root);
  EXPECT_TRUE(root.may_command);
  PeerInfo self{0, ::geteuid(), ::getegid(), true, false, "", {}};
  p.decide(self);
  EXPECT_TRUE(self.may_command);
  PeerInfo unknown;
  p.decide(unknown);
  EXPECT_FALSE(unknown.may_command);
}

}  // namespace
}  // namespace navd
