// SPDX-License-Identifier: Apache-2.0
#include "daemon/app/command_router.hpp"

#include "daemon/app/command_mapping.hpp"
#include "daemon/log/log.hpp"

namespace navd {

void CommandRouter::command(const protocol::Request& request, const PeerInfo& peer, ReplyCallback done) {
  if (request.cmd == protocol::Command::record_start || request.cmd == protocol::Command::record_stop) {
    recording_.command(request, std::move(done));
    return;
  }
  const std::optional<EngineCommandBody> body = engine_command_for(request);
  if (!body) {
    done(protocol::error_reply(request.id, "not a command this daemon executes"));
    return;
  }
  EngineCommand cmd;
  cmd.id = next_id();
  cmd.t_rx = nav::Time{time_.now()};
  cmd.body = *body;
  switch (nav_.push_command(cmd).result) {
    case NavThread::CommandPush::queued: break;
    case NavThread::CommandPush::queue_full:
      done(protocol::error_reply(request.id, "navigation thread busy: command queue full, try again"));
      return;
    case NavThread::CommandPush::replies_full:
      // Refused before it runs: executing it now could leave its reply (an accepted calibration
      // to save) with nowhere to go.
      log::warn("command {} refused: the replies of {} earlier commands are not taken yet", protocol::to_string(request.cmd),
                waiting_.size());
      done(protocol::error_reply(request.id, "navigation thread busy: earlier replies not delivered yet, try again"));
      return;
  }
  nav_.wake();
  // Recorded, so a replay of this recording takes the same decision at the same point.
  recording_.record_command(cmd.t_rx.ns, request);
  log::info("command {} (id {}) from uid {}", protocol::to_string(request.cmd), request.id, peer.uid);
  waiting_.emplace(cmd.id, Waiting{request, std::move(done)});
}

void CommandRouter::on_reply(const EngineReply& r) {
  auto it = waiting_.find(r.id);
  if (it == waiting_.end()) return;
  ReplyCallback done = std::move(it->second.done);
  const protocol::Request req = std::move(it->second.request);
  waiting_.erase(it);
  if (!r.ok) {
    log::info("command {} refused: {}", protocol::to_string(req.cmd), r.reason.data());
    done(protocol::error_reply(req.id, r.reason.data()));
    return;
  }
  persistence_.reply(req, r, std::move(done));
}

}  // namespace navd
