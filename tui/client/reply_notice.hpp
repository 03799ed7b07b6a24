// SPDX-License-Identifier: Apache-2.0
// A command's reply from navd in the pilot's words: what was written (the accept's `saved`,
// `accepted`, `stored` from the daemon's handler) or why it was refused.
#pragma once
#include "protocol/reply.hpp"
#include "protocol/request.hpp"
#include "tui/model/ui_state.hpp"

namespace navd::tui {

Notice notice_for_reply(protocol::Command cmd, const protocol::Reply& reply, bool utf8);

}  // namespace navd::tui
