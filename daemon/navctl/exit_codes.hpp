// SPDX-License-Identifier: Apache-2.0
// navctl's exit codes, for scripts (also in `navctl --help` and docs/protocol.md).
#pragma once

namespace navd::navctl {

inline constexpr int kExitOk = 0;           ///< done
inline constexpr int kExitRefused = 1;      ///< navd refused (the reason is on stderr)
inline constexpr int kExitUsage = 2;        ///< bad command line
inline constexpr int kExitNoConnect = 3;    ///< cannot connect to the socket
inline constexpr int kExitProtocol = 4;     ///< protocol error or timeout

inline constexpr const char* kExitCodesHelp =
    "Exit codes: 0 done, 1 refused by navd (reason on stderr), 2 usage error, "
    "3 cannot connect to the socket, 4 protocol error or timeout.";

}  // namespace navd::navctl
