// SPDX-License-Identifier: Apache-2.0
#include "daemon/control/peer_credentials.hpp"

#include <grp.h>
#include <pwd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <vector>

namespace navd {

namespace {

/// The peer's supplementary groups as the kernel recorded them at connect (SO_PEERGROUPS,
/// Linux 4.13); empty when the kernel would not say.
std::vector<gid_t> peer_groups(int fd) {
  std::vector<gid_t> groups(64);
  for (int attempt = 0; attempt < 2; ++attempt) {
    socklen_t len = static_cast<socklen_t>(groups.size() * sizeof(gid_t));
    if (getsockopt(fd, SOL_SOCKET, SO_PEERGROUPS, groups.data(), &len) == 0) {
      groups.resize(len / sizeof(gid_t));
      return groups;
    }
    if (errno != ERANGE) break;
    groups.resize(len / sizeof(gid_t) + 1);  // ERANGE: len says how much is needed
  }
  return {};
}

bool user_groups_contain(uid_t uid, gid_t gid) {
  std::vector<char> buf(16384);
  passwd pw{};
  passwd* found = nullptr;
  if (getpwuid_r(uid, &pw, buf.data(), buf.size(), &found) != 0 || found == nullptr) return false;
  int n = 64;
  std::vector<gid_t> groups(static_cast<std::size_t>(n));
  if (getgrouplist(pw.pw_name, pw.pw_gid, groups.data(), &n) < 0) {
    groups.resize(static_cast<std::size_t>(n));
    if (getgrouplist(pw.pw_name, pw.pw_gid, groups.data(), &n) < 0) return false;
  }
  for (int i = 0; i < n; ++i)
    if (groups[static_cast<std::size_t>(i)] == gid) return true;
  return false;
}

}  // namespace

std::optional<gid_t> lookup_group(const std::string& name) {
  if (name.empty()) return std::nullopt;
  std::vector<char> buf(16384);
  group gr{};
  group* found = nullptr;
  if (getgrnam_r(name.c_str(), &gr, buf.data(), buf.size(), &found) != 0 || found == nullptr) return std::nullopt;
  return gr.gr_gid;
}

PeerInfo read_peer_credentials(int fd) {
  PeerInfo peer;
  ucred cred{};
  socklen_t len = sizeof(cred);
  if (getsockopt(fd, SOL_SOCKET, SO_PEERCRED, &cred, &len) == 0 && len == sizeof(cred)) {
    peer.pid = cred.pid;
    peer.uid = cred.uid;
    peer.gid = cred.gid;
    peer.known = true;
    peer.groups = peer_groups(fd);
  }
  return peer;
}

CommandPermission::CommandPermission(std::string group)
    : group_(std::move(group)), gid_(lookup_group(group_)), own_uid_(geteuid()) {}

bool CommandPermission::in_group(const PeerInfo& peer) const {
  if (!gid_) return false;
  return peer.gid == *gid_ || std::find(peer.groups.begin(), peer.groups.end(), *gid_) != peer.groups.end() ||
         user_groups_contain(peer.uid, *gid_);
}

void CommandPermission::decide(PeerInfo& peer) const {
  peer.may_command = false;
  if (!peer.known) {
    peer.refusal = "permission denied: the peer's credentials are unknown";
    return;
  }
  if (peer.uid == 0 || peer.uid == own_uid_ || in_group(peer)) {
    peer.may_command = true;
    peer.refusal.clear();
    return;
  }
  peer.refusal = "permission denied: uid " + std::to_string(peer.uid) + " is not in group " + group_;
  if (!gid_) peer.refusal += " (the group does not exist: only root and navd's own user may send commands)";
}

}  // namespace navd
