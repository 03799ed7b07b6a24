// SPDX-License-Identifier: Apache-2.0
// What each navctl subcommand does, given a parsed command line. Each returns an exit code
// (exit_codes.hpp) and prints results on stdout, reasons on stderr.
#pragma once
#include <chrono>
#include <string>

#include "protocol/request.hpp"

namespace navd::navctl {

struct Connection {
  std::string socket_path;
  std::chrono::milliseconds timeout{5000};
};

int run_status(const Connection& c, bool json);
/// Until navd goes away (exit 4) or the user interrupts.
int run_watch(const Connection& c, bool json);
/// Any other request: prints "<cmd>: done" (and the result, when there is one) or the refusal.
int run_command(const Connection& c, const protocol::Request& request);

}  // namespace navd::navctl
