// SPDX-License-Identifier: Apache-2.0
#include "tui/app/options.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace navd::tui {

std::string usage() {
  // "Usage:" and "   or:" as help2man reads them (the manual page's SYNOPSIS).
  return "Usage: navtui [--socket PATH] [--ascii]\n"
         "   or: navtui --replay TELEMETRY.jsonl [--speed N] [--paused] [--ascii]\n"
         "  --socket PATH  navd's control socket (default $NAVD_SOCKET, else /run/navd/navd.sock)\n"
         "  --replay FILE  play a recorded telemetry stream (navctl watch --json) instead\n"
         "  --speed N      replay N times faster than recorded (default 1)\n"
         "  --paused       start the replay paused (space resumes, n steps)\n"
         "  --ascii        ASCII glyphs even in a UTF-8 locale\n"
         "  --help         print this help and exit\n"
         "  --version      print navtui's version and exit\n";
}

protocol::Result<Options> parse_options(const std::vector<std::string>& args, const char* env_socket) {
  using R = protocol::Result<Options>;
  Options o;
  o.socket_path = env_socket && *env_socket ? env_socket : kDefaultSocket;
  bool speed_given = false, socket_given = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](std::string& out) {
      if (i + 1 >= args.size()) return false;
      out = args[++i];
      return true;
    };
    std::string v;
    if (a == "--help" || a == "-h") o.help = true;
    else if (a == "--version") o.version = true;
    else if (a == "--ascii") o.force_ascii = true;
    else if (a == "--paused") o.start_paused = true;
    else if (a == "--socket") {
      if (!value(v) || v.empty()) return R::failure("--socket needs a path");
      o.socket_path = v;
      socket_given = true;
    } else if (a == "--replay") {
      if (!value(v) || v.empty()) return R::failure("--replay needs a telemetry file");
      o.replay_file = v;
    } else if (a == "--speed") {
      if (!value(v)) return R::failure("--speed needs a number");
      errno = 0;
      char* end = nullptr;
      const double s = std::strtod(v.c_str(), &end);
      if (errno != 0 || end == v.c_str() || *end != '\0' || !std::isfinite(s) || s <= 0 || s > 1e6)
        return R::failure("--speed: expected a number above 0 and at most 1e6, got \"" + v + "\"");
      o.speed = s;
      speed_given = true;
    } else {
      return R::failure("unknown argument \"" + a + "\"");
    }
  }
  if (o.replay_file && socket_given) return R::failure("--socket and --replay exclude each other");
  if (!o.replay_file && (speed_given || o.start_paused)) return R::failure("--speed and --paused need --replay");
  return R::success(o);
}

}  // namespace navd::tui
