// SPDX-License-Identifier: Apache-2.0
// navdecode: reads a byte stream of one sensor protocol (a file or stdin) and
// prints one JSON object per decoded message, then {"stats": {...}}.
// Exit status: 0 for any input however broken (garbage is data, not an
// error); 1 for an unreadable file; 2 for unusable decoder options; CLI11's
// codes for a bad command line (an unknown --protocol among them).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <vector>

#include "drivers/common/mono_clock.hpp"
#include "drivers/tools/decoders.hpp"
#include "drivers/common/errno_text.hpp"

int main(int argc, char** argv) {
  const auto& decoders = drivers::tools::all_decoders();
  CLI::App app{"navdecode: decode a sensor byte stream to JSON lines"};
  app.set_version_flag("--version", std::string("navdecode ") + NAVD_VERSION);
  std::vector<std::string> names;
  for (const auto& d : decoders) names.push_back(d.name);
  std::string protocol;
  drivers::tools::DecodeOptions opt;
  std::string input = "-";
  std::size_t chunk = 4096;
  app.add_option("--protocol,-p", protocol, "protocol to decode")
      ->required()
      ->check(CLI::IsMember(names));
  app.add_option("--format,-f", opt.format, "frame format (kvh1750: A, B or C)")
      ->check(CLI::IsMember({"A", "B", "C"}));
  app.add_option("--rate-hz", opt.rate_hz, "kvh1750: output data rate =DR (default 1000)")
      ->check(CLI::Range(1.0, 5000.0));
  app.add_option("--kvh-gyro", opt.kvh_gyro, "kvh1750: gyro output delta | rate (default delta)")
      ->check(CLI::IsMember({"delta", "rate"}));
  app.add_option("--kvh-angle", opt.kvh_angle, "kvh1750: angle unit rad | deg (default rad)")
      ->check(CLI::IsMember({"rad", "deg"}));
  app.add_option("--kvh-accel", opt.kvh_accel, "kvh1750: accel output g | dv (m/s per sample; default g)")
      ->check(CLI::IsMember({"g", "dv"}));
  app.add_flag("--allow-missing-checksum", opt.allow_missing_checksum,
               "gga-usbl, ptsag, psimssb: accept sentences without a checksum (Kongsberg: optional)");
  app.add_flag("--gga-depth-from-altitude", opt.gga_depth_from_altitude,
               "gga-usbl: the transponder depth is minus the GGA altitude");
  app.add_flag("--hold-for-gst", opt.hold_for_gst, "gga-usbl: a GGA waits for the GST of its time");
  app.add_option("--svs-pressure-unit", opt.svs_pressure_unit,
                 "minisvs: unit of an untagged pressure field, dbar | m | ft (default dbar)")
      ->check(CLI::IsMember({"dbar", "m", "ft"}));
  app.add_option("--chunk", chunk, "read size in bytes (exercises split frames)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1} << 20));
  app.add_option("input", input, "input file, or - for stdin");
  CLI11_PARSE(app, argc, argv);

  // CLI11 checked that the protocol is one of `decoders`.
  const auto it = std::find_if(decoders.begin(), decoders.end(),
                               [&](const auto& d) { return d.name == protocol; });
  auto decoder = it->make(opt);
  if (!decoder) return 2;

  std::FILE* f = stdin;
  if (input != "-") {
    f = std::fopen(input.c_str(), "rb");
    if (!f) {
      std::fprintf(stderr, "navdecode: cannot open %s: %s\n", input.c_str(), drivers::errno_text(errno).c_str());
      return 1;
    }
  }
  const drivers::tools::Emit emit = [](const nlohmann::json& j) {
    std::cout << j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
  };
  std::vector<std::uint8_t> buf(chunk);
  std::uint64_t bytes = 0;
  bool read_error = false;
  for (;;) {
    const std::size_t n = std::fread(buf.data(), 1, buf.size(), f);
    if (n > 0) {
      bytes += n;
      decoder->feed({buf.data(), n}, drivers::mono_now_ns(), emit);
    }
    if (n < buf.size()) {
      read_error = std::ferror(f) != 0;
      break;
    }
  }
  if (f != stdin) std::fclose(f);
  decoder->finish(emit);
  nlohmann::json stats = decoder->stats();
  stats["protocol"] = protocol;
  stats["bytes"] = bytes;
  std::cout << nlohmann::json{{"stats", stats}}.dump() << '\n';
  if (read_error) {
    std::fprintf(stderr, "navdecode: read error on %s\n", input.c_str());
    return 1;
  }
  return 0;
}
