// SPDX-License-Identifier: Apache-2.0
// The control socket's protocol version: every message carries it as "protocol"; a change that
// renames or removes a key bumps it (docs/protocol.md). Adding keys does not.
#pragma once

namespace navd::protocol {

inline constexpr const char* kVersion = "navd.v1";

}  // namespace navd::protocol
