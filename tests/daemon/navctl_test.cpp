// SPDX-License-Identifier: Apache-2.0
// navctl end to end against a ControlServer with a fake handler: exit codes 0/1/2/3/4,
// `status --json` prints one parseable object with the contract keys, and the permission check
// with a second uid (a forked child that drops to nobody and runs navctl).
#include <fcntl.h>
#include <grp.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "control_test_util.hpp"

namespace navd {
namespace {

struct NavctlRun {
  int exit_code = -1;
  std::string out, err;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// navctl with the given arguments; stdout and stderr captured in the fixture's directory.
NavctlRun navctl(const std::string& dir, const std::string& args) {
  const std::string out = dir + "/out.txt", err = dir + "/err.txt";
  const std::string cmd = std::string(NAVCTL_PATH) + " " + args + " >" + out + " 2>" + err;
  const int status = std::system(cmd.c_str());
  NavctlRun r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

std::string sock(const test::ServerFixture& f) { return "--socket " + f.socket_path(); }

TEST(Navctl, StatusJsonIsOneObjectWithTheContractKeys) {
  test::ServerFixture f;
  const NavctlRun r = navctl(f.dir.path(), sock(f) + " status --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << "exactly one line";
  const nlohmann::json j = nlohmann::json::parse(r.out, nullptr, false);
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j["protocol"], "navd.v1");
  EXPECT_TRUE(j["phase"].is_string());
  for (const char* k : {"lat_deg", "lon_deg", "h_m"}) EXPECT_TRUE(j["position"][k].is_number()) << k;
  EXPECT_EQ(j["sigma_position_ned_m"].size(), 3u);
  const nlohmann::json& c = j["calibration"];
  EXPECT_TRUE(c["state"].is_string());
  EXPECT_TRUE(c["reason"].is_string());
  for (const char* k : {"estimate", "sigma", "stored"}) {
    EXPECT_EQ(c[k]["misalignment_deg"].size(), 3u) << k;
    EXPECT_TRUE(c[k]["scale_factor"].is_number()) << k;
  }
  ASSERT_TRUE(j["sensors"].is_array());
  for (const char* k : {"name", "kind", "state", "rate_hz", "age_s"}) EXPECT_TRUE(j["sensors"][0].contains(k)) << k;
  EXPECT_TRUE(j["time_sync"]["state"].is_string());

  const NavctlRun human = navctl(f.dir.path(), sock(f) + " status");
  ASSERT_EQ(human.exit_code, 0) << human.err;
  EXPECT_NE(human.out.find("dead_reckoning"), std::string::npos) << human.out;
  EXPECT_NE(human.out.find("Complete a full port loop"), std::string::npos);
  // The DVL's altitude and the newest stored calibration (test::full_status()).
  EXPECT_NE(human.out.find("altitude 7."), std::string::npos) << human.out;
  EXPECT_NE(human.out.find("last accept gamma,k 2024-05-01T12:00:00.000Z (3 in history)"), std::string::npos) << human.out;
}

TEST(Navctl, CommandsExitZeroWhenDoneOneWhenRefused) {
  test::ServerFixture f;
  NavctlRun r = navctl(f.dir.path(), sock(f) + " calibration start");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = navctl(f.dir.path(), sock(f) + " calibration accept");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("not converged: sigma_above_threshold"), std::string::npos) << r.err;
  r = navctl(f.dir.path(), sock(f) + " calibration accept --only gamma,k --force");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const char* args : {" calibration abort", " calibration reject", " record start", " record stop", " alignment restart",
                           " calibration set --misalignment-deg 0.5,-1,2 --scale-factor 0.002"}) {
    r = navctl(f.dir.path(), sock(f) + args);
    EXPECT_EQ(r.exit_code, 0) << args << ": " << r.err;
  }
  const std::vector<protocol::Request> seen = f.handler.seen();
  ASSERT_EQ(seen.size(), 9u);
  EXPECT_EQ(seen[2].accept.only, (std::array<bool, 4>{false, false, true, true}));
  EXPECT_TRUE(seen[2].accept.force);
  EXPECT_EQ(seen[8].cmd, protocol::Command::calibration_set_stored);
  EXPECT_EQ(seen[8].set_stored.calibration.misalignment_deg, (protocol::Vec3{0.5, -1.0, 2.0}));
}

TEST(Navctl, UsageConnectAndTimeoutErrorsHaveTheirCodes) {
  test::ServerFixture f;
  EXPECT_EQ(navctl(f.dir.path(), sock(f) + " calibration accept --only delta").exit_code, 2);
  EXPECT_EQ(navctl(f.dir.path(), sock(f) + " frobnicate").exit_code, 2);
  EXPECT_EQ(navctl(f.dir.path(), "--socket " + f.dir.path() + "/nobody.sock status").exit_code, 3);
  EXPECT_EQ(navctl(f.dir.path(), "--help").exit_code, 0);
  f.handler.silent = true;
  const NavctlRun r = navctl(f.dir.path(), sock(f) + " --timeout 0.3 calibration start");
  EXPECT_EQ(r.exit_code, 4);
  EXPECT_NE(r.err.find("timed out"), std::string::npos) << r.err;
}

TEST(Navctl, WatchJsonPrintsTelemetryLines) {
  test::ServerFixture f;
  const std::string out = f.dir.path() + "/watch.txt";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string socket = f.socket_path();
    ::freopen(out.c_str(), "w", stdout);
    ::execl(NAVCTL_PATH, "navctl", "--socket", socket.c_str(), "watch", "--json", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ASSERT_TRUE(f.wait_until([](const ControlServer& s) { return s.subscribers() == 1; }));
  for (int i = 0; i < 3; ++i) f.run_on_io([&] { f.server->publish_telemetry(test::full_status()); });
  // Stopping the server ends the stream: navctl exits 4 (navd went away).
  f.run_on_io([&] { f.server->stop(); });
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  EXPECT_EQ(WEXITSTATUS(status), 4);
  std::istringstream lines(slurp(out));
  std::string line;
  int n = 0;
  while (std::getline(lines, line)) {
    protocol::Result<protocol::ServerMessage> m = protocol::parse_server_line(line);
    ASSERT_TRUE(m.ok()) << m.error();
    EXPECT_EQ(m->type, protocol::ServerMessage::Type::telemetry);
    ++n;
  }
  EXPECT_EQ(n, 3);
}

/// Runs navctl as uid 65534 (nobody) with primary group `gid`; its exit code.
int navctl_as_nobody(const std::string& socket, gid_t gid, const char* a1, const char* a2, const char* a3) {
  const pid_t pid = ::fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    if (::setgroups(0, nullptr) != 0 || ::setgid(gid) != 0 || ::setuid(65534) != 0) ::_exit(120);
    ::freopen("/dev/null", "w", stdout);
    ::freopen("/dev/null", "w", stderr);
    ::execl(NAVCTL_PATH, "navctl", "--socket", socket.c_str(), a1, a2, a3, static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  if (::waitpid(pid, &status, 0) != pid || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

TEST(Navctl, CommandsNeedTheGroupQueriesDoNot) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root to run a client under a second uid";
  const std::optional<gid_t> daemon_gid = lookup_group("daemon");
  if (!daemon_gid) GTEST_SKIP() << "no group 'daemon' on this machine";
  ControlOptions opt;
  opt.group = "daemon";
  opt.socket_mode = 0666;  // let nobody reach the socket: the command check is what is tested
  test::ServerFixture f(opt);
  ASSERT_EQ(::chmod(f.dir.path().c_str(), 0711), 0);
  EXPECT_EQ(navctl_as_nobody(f.socket_path(), 65534, "calibration", "start", nullptr), 1);
  EXPECT_EQ(navctl_as_nobody(f.socket_path(), 65534, "status", "--json", nullptr), 0);
  EXPECT_EQ(f.counters().permission_denied, 1u);
  EXPECT_TRUE(f.handler.seen().empty());
  // In the group (primary gid): allowed.
  EXPECT_EQ(navctl_as_nobody(f.socket_path(), *daemon_gid, "calibration", "start", nullptr), 0);
  EXPECT_EQ(f.handler.seen().size(), 1u);
}

TEST(Navctl, RefusalNamesTheUidAndGroup) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root to run a client under a second uid";
  if (!lookup_group("daemon")) GTEST_SKIP() << "no group 'daemon' on this machine";
  ControlOptions opt;
  opt.group = "daemon";
  opt.socket_mode = 0666;
  test::ServerFixture f(opt);
  ASSERT_EQ(::chmod(f.dir.path().c_str(), 0711), 0);
  const std::string err = f.dir.path() + "/nobody_err.txt";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    // Open the file while still root: nobody may not create files in the private directory.
    const int fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
    if (fd < 0 || ::dup2(fd, 2) < 0) ::_exit(121);
    if (::setgroups(0, nullptr) != 0 || ::setgid(65534) != 0 || ::setuid(65534) != 0) ::_exit(120);
    ::freopen("/dev/null", "w", stdout);
    const std::string socket = f.socket_path();
    ::execl(NAVCTL_PATH, "navctl", "--socket", socket.c_str(), "record", "start", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  EXPECT_EQ(WEXITSTATUS(status), 1);
  EXPECT_NE(slurp(err).find("permission denied: uid 65534 is not in group daemon"), std::string::npos) << slurp(err);
}

}  // namespace
}  // namespace navd
