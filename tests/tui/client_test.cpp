// SPDX-License-Identifier: Apache-2.0
// navtui's non-blocking client against a fake navd (history on every (re)connect, commands,
// read-only on a permission refusal, reconnecting with back-off), the replay source, the
// command line, and the pilot's words for navd's replies.
#include <gtest/gtest.h>
#include <poll.h>

#include <fstream>
#include <functional>

#include "fake_navd.hpp"
#include "protocol/reply.hpp"
#include "telemetry_script.hpp"
#include "tui/app/options.hpp"
#include "tui/client/replay_source.hpp"
#include "tui/client/reply_notice.hpp"
#include "tui/client/socket_client.hpp"

namespace navd::tui {
namespace {

using Clock = std::chrono::steady_clock;

protocol::History history_of(const protocol::Status& s, std::size_t n) {
  protocol::History h;
  h.active = true;
  h.generation = s.calibration.generation;
  h.started_t_s = s.calibration.started_t_s;
  h.origin = s.position;
  for (std::size_t i = 0; i < n; ++i) {
    protocol::HistorySample x;
    x.t_s = h.started_t_s + static_cast<double>(i);
    h.samples.push_back(x);
    h.track.push_back({x.t_s, 0.0, static_cast<double>(i), 90.0});
  }
  return h;
}

// Run the client's poll loop until `done` or a generous deadline (a hang fails, slowness does not).
bool pump(SocketClient& c, const std::function<bool()>& done) {
  const auto deadline = Clock::now() + std::chrono::seconds(20);
  while (Clock::now() < deadline) {
    if (done()) return true;
    const auto wait = std::min<long>(50, c.tick(Clock::now()).count());
    pollfd p{c.fd(), c.poll_events(), 0};
    ::poll(&p, c.fd() >= 0 ? 1 : 0, static_cast<int>(wait));
    c.on_ready(c.fd() >= 0 ? p.revents : 0, Clock::now());
  }
  return done();
}

TEST(TuiClient, SubscribesRestoresHistorySendsCommandsAndReconnects) {
  test::TempDir dir;
  const std::string sock = dir.path + "/navd.sock";
  const protocol::Status st = test::converged_status();
  test::FakeNavd navd(sock, st, history_of(st, 7));
  SocketClient client(sock);
  std::optional<protocol::History> hist;
  std::optional<protocol::Status> status;
  ASSERT_TRUE(pump(client, [&] {
    if (auto h = client.take_history()) hist = h;
    if (auto s = client.take_status()) status = s;
    return hist && status;
  }));
  EXPECT_EQ(hist->samples.size(), 7u);
  EXPECT_EQ(client.connection().state, Connection::State::connected);
  EXPECT_EQ(status->calibration.state, "converged");

  protocol::Request accept;
  accept.cmd = protocol::Command::calibration_accept;
  accept.accept.only = {false, false, true, true};
  std::string why;
  std::int64_t id = 0;
  ASSERT_TRUE(client.send(accept, why, id)) << why;
  std::optional<SocketClient::CommandReply> reply;
  ASSERT_TRUE(pump(client, [&] { return bool(reply = client.take_reply()); }));
  EXPECT_TRUE(reply->reply.ok);
  EXPECT_EQ(reply->cmd, protocol::Command::calibration_accept);
  const auto reqs = navd.requests();
  ASSERT_EQ(reqs.back().cmd, protocol::Command::calibration_accept);
  EXPECT_EQ(reqs.back().accept.only, (std::array<bool, 4>{false, false, true, true}));

  // Away until the client has noticed, then back (no fixed time away to race with).
  navd.restart(std::chrono::hours(1));
  ASSERT_TRUE(pump(client, [&] { return client.connection().state == Connection::State::reconnecting; }));
  EXPECT_NE(client.connection().detail.find("retry in"), std::string::npos);
  navd.come_back();
  hist.reset();
  ASSERT_TRUE(pump(client, [&] { return bool(hist = client.take_history()); }));
  EXPECT_EQ(client.connection().state, Connection::State::connected);
  EXPECT_EQ(navd.count(protocol::Command::history), 2);
  EXPECT_EQ(navd.count(protocol::Command::subscribe), 2);

  navd.refuse_commands("permission denied: uid 65534 is not in group navd");
  ASSERT_TRUE(client.send(accept, why, id));
  ASSERT_TRUE(pump(client, [&] { return bool(reply = client.take_reply()); }));
  EXPECT_FALSE(reply->reply.ok);
  EXPECT_TRUE(client.connection().read_only);
  EXPECT_EQ(client.connection().read_only_reason, "permission denied: uid 65534 is not in group navd");
}

TEST(TuiClient, NoDaemonMeansConnectingWithBackOffNeverABlock) {
  test::TempDir dir;
  SocketClient client(dir.path + "/absent.sock");
  const auto now = Clock::now();
  const auto first = client.tick(now);
  EXPECT_EQ(client.connection().state, Connection::State::connecting);
  EXPECT_NE(client.connection().detail.find("cannot connect"), std::string::npos);
  const auto second = client.tick(now + first);
  EXPECT_GT(second, first);  // back-off grows
  std::string why;
  std::int64_t id = 0;
  EXPECT_FALSE(client.send(protocol::Request{}, why, id));
  EXPECT_EQ(why, "not connected to navd");
}

TEST(TuiReplay, PlaysRecordsSkipsBadLinesAndSteps) {
  test::TempDir dir;
  const std::string file = dir.path + "/t.jsonl";
  auto run = test::scripted_calibration();
  {
    std::ofstream out(file);
    out << protocol::telemetry_line(run.lines[0]) << "garbage\n\n" << protocol::telemetry_line(run.lines[1])
        << protocol::telemetry_line(run.lines[2]);
  }
  const auto t0 = Clock::now();
  auto r = ReplaySource::open(file, 4.0, t0);  // 4 s between records at x4: 1 s apart
  ASSERT_TRUE(r) << r.error();
  EXPECT_EQ(r->due(t0).size(), 1u);
  EXPECT_TRUE(r->due(t0 + std::chrono::milliseconds(500)).empty());
  EXPECT_EQ(r->due(t0 + std::chrono::milliseconds(1001)).size(), 1u);
  EXPECT_NE(r->connection().detail.find("1 bad lines skipped (line 2:"), std::string::npos) << r->connection().detail;
  r->toggle_pause(t0);
  EXPECT_TRUE(r->due(t0 + std::chrono::seconds(100)).empty());
  auto s = r->step();
  ASSERT_TRUE(s);
  EXPECT_EQ(s->t_s, run.lines[2].t_s);
  EXPECT_FALSE(r->step());
  EXPECT_EQ(r->connection().state, Connection::State::replay_ended);
  EXPECT_TRUE(r->connection().read_only);

  EXPECT_FALSE(ReplaySource::open(dir.path + "/missing.jsonl", 1.0, t0));
  {
    std::ofstream out(dir.path + "/bad.jsonl");
    out << "{\"protocol\":\"navd.v1\",\"type\":\"telemetry\"}\nnot json\n";
  }
  auto bad = ReplaySource::open(dir.path + "/bad.jsonl", 1.0, t0);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().find("no readable telemetry line (first error: line 1:"), std::string::npos) << bad.error();
}

TEST(TuiOptions, SocketReplaySpeedAndErrors) {
  auto o = parse_options({}, nullptr);
  ASSERT_TRUE(o);
  EXPECT_EQ(o->socket_path, "/run/navd/navd.sock");
  EXPECT_EQ(parse_options({}, "/tmp/n.sock")->socket_path, "/tmp/n.sock");
  EXPECT_EQ(parse_options({"--socket", "/x"}, "/tmp/n.sock")->socket_path, "/x");
  o = parse_options({"--replay", "f.jsonl", "--speed", "20", "--paused"}, nullptr);
  ASSERT_TRUE(o);
  EXPECT_EQ(*o->replay_file, "f.jsonl");
  EXPECT_EQ(o->speed, 20.0);
  EXPECT_TRUE(o->start_paused);
  for (const std::vector<std::string>& bad :
       {std::vector<std::string>{"--speed", "2"}, {"--replay", "f", "--speed", "nan"}, {"--replay", "f", "--speed", "-1"},
        {"--replay", "f", "--speed", "3x"}, {"--socket"}, {"--bogus"}, {"--replay", "f", "--socket", "/s"}})
    EXPECT_FALSE(parse_options(bad, nullptr)) << bad[0];
}

TEST(TuiReplyNotice, SaysWhatWasWrittenOrWhyNot) {
  protocol::Reply ok = protocol::ok_reply(
      1, {{"saved", true}, {"accepted", {"gamma", "k"}}, {"stored", {{"misalignment_deg", {0.0, 0.5, 1.61}}, {"scale_factor", 0.0041}}}});
  Notice n = notice_for_reply(protocol::Command::calibration_accept, ok, false);
  EXPECT_EQ(n.text, "accepted gamma, k; stored now alpha +0.000 deg beta +0.500 deg gamma +1.610 deg k +0.410 % (saved to the calibration file)");
  EXPECT_EQ(n.style, Style::ok);
  protocol::Reply unsaved = protocol::ok_reply(1, {{"saved", false}, {"save_error", "disk full"}, {"accepted", {"k"}}});
  EXPECT_NE(notice_for_reply(protocol::Command::calibration_accept, unsaved, true).text.find("NOT saved: disk full"), std::string::npos);
  protocol::Reply refused = protocol::error_reply(1, "not converged: sigma_above_threshold");
  n = notice_for_reply(protocol::Command::calibration_accept, refused, true);
  EXPECT_EQ(n.text, "calibration.accept refused: not converged: sigma_above_threshold");
  EXPECT_EQ(n.style, Style::bad);
}

}  // namespace
}  // namespace navd::tui
