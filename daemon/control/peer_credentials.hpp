// SPDX-License-Identifier: Apache-2.0
// Who is on the other end of a control connection (SO_PEERCRED and SO_PEERGROUPS, unix(7)) and
// whether they may send commands: root, navd's own uid, or a member of the configured group
// (primary gid, the supplementary groups the process held when it connected, or the groups its
// user is listed in (getgrouplist(3))). Both socket options are the kernel's record of the
// connect, so neither a hidden /proc (ProtectProc=invisible) nor a reused pid can mislead the
// check. Read-only requests are open to anyone who could connect: the socket's 0660 mode and
// group already decide that.
#pragma once
#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

namespace navd {

struct PeerInfo {
  pid_t pid = 0;
  uid_t uid = 0;
  gid_t gid = 0;
  bool known = false;         ///< SO_PEERCRED answered
  bool may_command = false;
  std::string refusal;        ///< why not, in words, when !may_command
  std::vector<gid_t> groups;  ///< supplementary groups at connect time (SO_PEERGROUPS)
};

/// SO_PEERCRED and SO_PEERGROUPS of a connected Unix socket; known = false when the kernel
/// would not say who it is (no groups: only the primary gid and the user's listed groups count).
PeerInfo read_peer_credentials(int fd);

class CommandPermission {
 public:
  /// Resolves the group name once; a group that does not exist leaves root and our uid.
  explicit CommandPermission(std::string group);

  const std::string& group() const { return group_; }
  std::optional<gid_t> group_gid() const { return gid_; }
  /// Fills peer.may_command and peer.refusal.
  void decide(PeerInfo& peer) const;

 private:
  bool in_group(const PeerInfo& peer) const;

  std::string group_;
  std::optional<gid_t> gid_;
  uid_t own_uid_;
};

/// The numeric id of a group name, if it exists.
std::optional<gid_t> lookup_group(const std::string& name);

}  // namespace navd
