// SPDX-License-Identifier: Apache-2.0
// The control socket's commands on their way: record.* to the recording, every other one
// (calibration.*, alignment.restart) to the navigation thread as an engine command, waiting
// there for its reply by id; the reply goes back to the client that asked, through the store's
// save when the command changed the stored calibration. A command whose reply could not be
// delivered is refused before it runs, never executed and left unanswered.
#pragma once
#include <cstdint>
#include <map>

#include "daemon/app/calibration_persistence.hpp"
#include "daemon/app/recording_control.hpp"
#include "daemon/app/time_base.hpp"
#include "daemon/control/control_handler.hpp"
#include "daemon/core/engine_command.hpp"
#include "daemon/core/nav_thread.hpp"

namespace navd {

class CommandRouter {
 public:
  CommandRouter(const TimeBase& time, NavThread& nav, RecordingControl& recording, CalibrationPersistence& persistence)
      : time_(time), nav_(nav), recording_(recording), persistence_(persistence) {}

  void command(const protocol::Request& request, const PeerInfo& peer, ReplyCallback done);
  /// An engine reply: answers the command it belongs to (one not waited for is ignored).
  void on_reply(const EngineReply& r);
  /// Engine command ids, shared with the commands the daemon sends itself (a resume).
  std::uint64_t next_id() { return next_command_id_++; }

 private:
  struct Waiting {
    protocol::Request request;
    ReplyCallback done;
  };

  const TimeBase& time_;
  NavThread& nav_;
  RecordingControl& recording_;
  CalibrationPersistence& persistence_;
  std::map<std::uint64_t, Waiting> waiting_;  ///< engine command id -> the request and its reply
  std::uint64_t next_command_id_ = 1;
};

}  // namespace navd
