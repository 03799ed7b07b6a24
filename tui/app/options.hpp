// SPDX-License-Identifier: Apache-2.0
// navtui's command line: --socket PATH (default $NAVD_SOCKET, else /run/navd/navd.sock) or
// --replay FILE [--speed N] [--paused]; --ascii forces ASCII glyphs; --help, --version.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "protocol/result.hpp"

namespace navd::tui {

inline constexpr const char* kDefaultSocket = "/run/navd/navd.sock";

struct Options {
  std::string socket_path;
  std::optional<std::string> replay_file;
  double speed = 1.0;
  bool start_paused = false;
  bool force_ascii = false;
  bool help = false;
  bool version = false;
};

/// `env_socket`: $NAVD_SOCKET (null when unset).
protocol::Result<Options> parse_options(const std::vector<std::string>& args, const char* env_socket);
std::string usage();

}  // namespace navd::tui
