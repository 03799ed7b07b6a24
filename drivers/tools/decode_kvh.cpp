// SPDX-License-Identifier: Apache-2.0
// navdecode adapter: --protocol kvh1750 --format A|B|C (KVH 1750/1775 binary,
// drivers/kvh). Increments are converted with KvhConfig's *unconfirmed*
// default units (delta angle in rad, accel in g, 1000 Hz) unless --rate-hz /
// --kvh-gyro / --kvh-angle / --kvh-accel say otherwise (navdecode_main checks
// their values). JSON keys: json_kvh.hpp.
#include <cstdio>

#include "drivers/kvh/kvh_convert.hpp"
#include "drivers/kvh/kvh_parser.hpp"
#include "drivers/tools/decoders.hpp"
#include "drivers/tools/json_kvh.hpp"

namespace drivers::tools {

std::unique_ptr<Decoder> make_kvh_decoder(const DecodeOptions& opt) {
  kvh::KvhConfig cfg;
  if (opt.format == "B") cfg.format = kvh::KvhFormat::B;
  else if (opt.format == "C") cfg.format = kvh::KvhFormat::C;
  else if (!opt.format.empty() && opt.format != "A") {
    std::fprintf(stderr, "navdecode: kvh1750 --format must be A, B or C\n");
    return nullptr;
  }
  if (opt.rate_hz > 0.0) cfg.data_rate_hz = opt.rate_hz;
  if (opt.kvh_gyro == "rate") cfg.gyro_mode = kvh::KvhGyroMode::rate;
  if (opt.kvh_angle == "deg") cfg.angle_unit = kvh::KvhAngleUnit::deg;
  if (opt.kvh_accel == "dv") cfg.accel_mode = kvh::KvhAccelMode::delta_velocity_mps;
  if (const char* why = kvh::kvh_config_error(cfg)) {
    std::fprintf(stderr, "navdecode: kvh1750: %s\n", why);
    return nullptr;
  }
  return make_parser_decoder<kvh::KvhParser>(&kvh_to_json, cfg);
}

}  // namespace drivers::tools
