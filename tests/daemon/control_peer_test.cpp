// SPDX-License-Identifier: Apache-2.0
// The command permission against real peers: a forked child takes another uid and a
// supplementary group (setgroups/setgid/setuid, which needs root: CI runs the tests as root),
// connects and exits. The decision must come from what the kernel recorded at the connect
// (SO_PEERCRED, SO_PEERGROUPS): the child's /proc entry is gone by then, as it would be hidden
// under ProtectProc=invisible, and its pid may belong to another process already.
#include <gtest/gtest.h>

#include <grp.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstring>
#include <string>
#include <vector>

#include "daemon/control/peer_credentials.hpp"

namespace navd {
namespace {

// Ids without a passwd entry: the user database (getgrouplist) cannot vouch for them.
constexpr uid_t kStrangerUid = 54321;

/// A listening Unix socket in the abstract namespace (no file, no file permissions to pass).
class Listener {
 public:
  Listener() {
    fd_ = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
    addr_.sun_family = AF_UNIX;
    const std::string name = "navd-peer-test-" + std::to_string(::getpid()) + "-" + std::to_string(++serial_);
    std::memcpy(addr_.sun_path + 1, name.data(), name.size());  // sun_path[0] = 0: abstract
    len_ = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + 1 + name.size());
    if (fd_ >= 0 && (::bind(fd_, reinterpret_cast<sockaddr*>(&addr_), len_) != 0 || ::listen(fd_, 4) != 0)) {
      ::close(fd_);
      fd_ = -1;
    }
  }
  ~Listener() {
    if (fd_ >= 0) ::close(fd_);
  }
  Listener(const Listener&) = delete;
  Listener& operator=(const Listener&) = delete;
  bool ok() const { return fd_ >= 0; }
  int fd() const { return fd_; }
  const sockaddr_un& addr() const { return addr_; }
  socklen_t len() const { return len_; }

 private:
  static inline int serial_ = 0;
  int fd_ = -1;
  sockaddr_un addr_{};
  socklen_t len_ = 0;
};

struct Connected {
  int fd = -1;          ///< the accepted end (-1: the child never connected)
  int child_exit = -1;  ///< the child's exit code: 0, or the step that failed
};

/// Forks a child that takes uid/gid `id` and exactly `groups` as its supplementary groups,
/// connects to `l` and exits at once; returns the accepted connection once the child is gone.
Connected connect_as(const Listener& l, uid_t id, gid_t primary, const std::vector<gid_t>& groups) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::setgroups(groups.size(), groups.data()) != 0) ::_exit(2);
    if (::setgid(primary) != 0) ::_exit(3);
    if (::setuid(id) != 0) ::_exit(4);
    const int s = ::socket(AF_UNIX, SOCK_STREAM, 0);
    if (s < 0 || ::connect(s, reinterpret_cast<const sockaddr*>(&l.addr()), l.len()) != 0) ::_exit(5);
    ::_exit(0);
  }
  Connected c;
  if (pid < 0) return c;
  // The child exits right after its connect; the connection waits in the backlog.
  int status = 0;
  ::waitpid(pid, &status, 0);
  c.child_exit = WIFEXITED(status) ? WEXITSTATUS(status) : 100;
  pollfd p{l.fd(), POLLIN, 0};
  if (c.child_exit == 0 && ::poll(&p, 1, 30'000) == 1) c.fd = ::accept4(l.fd(), nullptr, nullptr, SOCK_CLOEXEC);
  return c;
}

/// A group of this machine other than root's, by name (the permission is configured by name).
std::string some_group(gid_t* gid) {
  for (const char* name : {"daemon", "nogroup", "users", "adm"})
    if (const std::optional<gid_t> g = lookup_group(name); g && *g != 0) {
      *gid = *g;
      return name;
    }
  return "";
}

class ControlPeerAsAnotherUser : public ::testing::Test {
 protected:
  void SetUp() override {
    if (::geteuid() != 0) GTEST_SKIP() << "needs root to fork a child with another uid and groups (CI runs as root)";
    group_ = some_group(&gid_);
    ASSERT_FALSE(group_.empty()) << "no group daemon, nogroup, users or adm on this machine";
    ASSERT_TRUE(listener_.ok()) << std::strerror(errno);
  }
  PeerInfo decided(uid_t id, gid_t primary, const std::vector<gid_t>& groups) {
    const Connected c = connect_as(listener_, id, primary, groups);
    EXPECT_EQ(c.child_exit, 0) << "child failed at step " << c.child_exit << " (2 setgroups, 3 setgid, 4 setuid, 5 connect)";
    PeerInfo peer;
    if (c.fd >= 0) {
      peer = read_peer_credentials(c.fd);
      ::close(c.fd);
    }
    CommandPermission(group_).decide(peer);
    return peer;
  }
  Listener listener_;
  std::string group_;
  gid_t gid_ = 0;
};

TEST_F(ControlPeerAsAnotherUser, ASupplementaryGroupAtConnectTimeMayCommand) {
  const PeerInfo peer = decided(kStrangerUid, kStrangerUid, {gid_});
  ASSERT_TRUE(peer.known);
  EXPECT_EQ(peer.uid, kStrangerUid);
  EXPECT_EQ(peer.gid, kStrangerUid);
  EXPECT_NE(std::find(peer.groups.begin(), peer.groups.end(), gid_), peer.groups.end());
  EXPECT_TRUE(peer.may_command) << peer.refusal;
}

TEST_F(ControlPeerAsAnotherUser, WithoutTheGroupIsRefusedWithTheReason) {
  const PeerInfo peer = decided(kStrangerUid + 1, kStrangerUid + 1, {kStrangerUid + 1});
  ASSERT_TRUE(peer.known);
  EXPECT_EQ(peer.uid, kStrangerUid + 1);
  EXPECT_FALSE(peer.may_command);
  EXPECT_EQ(peer.refusal, "permission denied: uid " + std::to_string(kStrangerUid + 1) + " is not in group " + group_);
}

TEST_F(ControlPeerAsAnotherUser, ThePrimaryGroupMayCommand) {
  const PeerInfo peer = decided(kStrangerUid + 2, gid_, {});
  ASSERT_TRUE(peer.known);
  EXPECT_EQ(peer.gid, gid_);
  EXPECT_TRUE(peer.groups.empty());
  EXPECT_TRUE(peer.may_command) << peer.refusal;
}

}  // namespace
}  // namespace navd
