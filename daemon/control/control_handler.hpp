// SPDX-License-Identifier: Apache-2.0
// What the control server asks of the rest of navd. Called on the I/O thread only; the server
// serialises and writes the answers. Commands are asynchronous: the handler forwards them
// (e.g. to the navigation thread) and calls `done` once, later, on the I/O thread. A `done`
// called after the client left is harmless.
#pragma once
#include <functional>

#include "daemon/control/peer_credentials.hpp"
#include "protocol/history.hpp"
#include "protocol/reply.hpp"
#include "protocol/request.hpp"
#include "protocol/status.hpp"

namespace navd {

using ReplyCallback = std::function<void(protocol::Reply)>;

class ControlHandler {
 public:
  virtual ~ControlHandler() = default;
  /// The latest status (answer to "status").
  virtual protocol::Status status() = 0;
  /// The calibration history (answer to "history").
  virtual protocol::History history() = 0;
  /// calibration.*, alignment.restart, record.*: only from permitted peers (already checked).
  /// The reply's id is set by the server.
  virtual void command(const protocol::Request& request, const PeerInfo& peer, ReplyCallback done) = 0;
};

}  // namespace navd
