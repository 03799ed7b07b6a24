// SPDX-License-Identifier: Apache-2.0
#include "daemon/app/replay.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include <nlohmann/json.hpp>

#include "daemon/app/command_mapping.hpp"
#include "daemon/app/start_marker.hpp"
#include "daemon/config/config_loader.hpp"
#include "daemon/control/status_builder.hpp"
#include "daemon/core/nav_engine.hpp"
#include "daemon/core/sensor_channel.hpp"
#include "daemon/log/log.hpp"
#include "daemon/output/step_outputs.hpp"
#include "daemon/record/log_reader.hpp"
#include "protocol/status_json.hpp"

namespace navd {

namespace {

/// Feeds the engine directly and composes the NMEA stream after every IMU step as the
/// navigation thread does (nav_thread.cpp), on the recording's time base: the same bytes give
/// the same sentences.
class ReplaySink final : public NavInputSink {
 public:
  ReplaySink(NavEngine& engine, std::optional<NmeaOutputOptions> out, std::ostream* nmea)
      : engine_(engine),
        nmea_(nmea),
        outputs_(out && nmea ? std::vector<NmeaOutputOptions>{*out} : std::vector<NmeaOutputOptions>{}) {}
  bool push_imu(const ImuInput& in) override {
    engine_.on_imu(in);
    ++imu_;
    if (outputs_.size() > 0) {
      engine_.fill(snap_);
      std::optional<std::int64_t> utc;
      if (in.utc_unix_ns) utc = *in.utc_unix_ns + (snap_.solution.t.ns - in.sample.t.ns);
      outputs_.compose(snap_, utc, in.t_rx.ns, [&](std::size_t, const NmeaBatch& b) {
        nmea_->write(b.text.data(), static_cast<std::streamsize>(b.text.size()));
      });
    }
    return true;
  }
  bool push_aiding(const AidingInput& in) override {
    engine_.on_aiding(in);
    return true;
  }
  std::uint64_t imu() const { return imu_; }

 private:
  NavEngine& engine_;
  std::ostream* nmea_;
  StepOutputs outputs_;
  NavSnapshot snap_;
  std::uint64_t imu_ = 0;
};

std::vector<std::string> expand(const std::vector<std::string>& in) {
  std::vector<std::string> out;
  for (const std::string& f : in) {
    if (std::filesystem::is_directory(f)) {
      for (const std::string& g : record::list_log_files(f)) out.push_back(g);
    } else {
      out.push_back(f);
    }
  }
  return out;
}

nlohmann::json summary(const NavEngine& e, const record::LogReader& r, std::uint64_t imu, std::uint64_t commands) {
  NavSnapshot s;
  e.fill(s);
  const DaemonHealth none;
  const protocol::Status st = build_status(s, none);
  nlohmann::json j;
  j["records"] = r.records_read();
  j["imu_samples"] = imu;
  j["commands"] = commands;
  nlohmann::json dmg = nlohmann::json::array();
  for (const record::LogDamage& d : r.damage()) dmg.push_back(record::describe(d));
  j["damage"] = dmg;
  j["final"] = protocol::to_json(st);
  return j;
}

}  // namespace

int run_replay(const ReplayOptions& opt) {
  record::LogReader reader(expand(opt.files));
  std::optional<record::LogEntry> first = reader.next();
  if (!first || !reader.header()) {
    for (const record::LogDamage& d : reader.damage()) log::error("replay: {}", record::describe(d));
    log::error("replay: nothing readable in the given files");
    return 1;
  }
  ConfigResult cr = parse_config(reader.header()->config_text, "recorded configuration");
  if (!cr.config) {
    for (const ConfigError& e : cr.errors) log::error("replay: {}", e.to_string());
    return 78;
  }
  DaemonConfig cfg = *cr.config;
  UtcClock utc(cfg.clock);
  nav::DvlCalibration start_cal = cfg.uncalibrated_prior;
  std::ofstream nmea_file;
  std::ostream* nmea = nullptr;
  if (!opt.nmea_out.empty()) {
    nmea_file.open(opt.nmea_out, std::ios::binary | std::ios::trunc);
    if (!nmea_file) {
      log::error("replay: cannot write {}", opt.nmea_out);
      return 1;
    }
    nmea = &nmea_file;
  }
  std::optional<NmeaOutputOptions> out;
  if (!cfg.outputs.empty()) out = cfg.outputs.front();
  else out = NmeaOutputOptions{};

  // The engine is built at the first record: a start marker may carry the calibration navd ran with.
  if (first->record.type == record::RecordType::marker) {
    const std::string_view text(reinterpret_cast<const char*>(first->record.payload.data()), first->record.payload.size());
    if (auto c = parse_start_marker(text)) start_cal = *c;
  }
  NavEngine engine(cfg, start_cal);
  ReplaySink sink(engine, out, nmea);
  std::vector<std::unique_ptr<SensorChannel>> channels(cfg.sensors.size());
  for (std::size_t i = 0; i < cfg.sensors.size(); ++i)
    if (cfg.sensors[i].enabled)
      channels[i] = std::make_unique<SensorChannel>(static_cast<SensorIndex>(i), cfg.sensors[i], cfg, utc, sink);

  const auto wall0 = std::chrono::steady_clock::now();
  const std::int64_t t0 = first->record.t_mono_ns;
  std::uint64_t commands = 0, unknown_sources = 0;
  for (std::optional<record::LogEntry> e = std::move(first); e; e = reader.next()) {
    const record::LogRecord& r = e->record;
    if (opt.speed > 0) {
      const auto due = wall0 + std::chrono::nanoseconds(static_cast<std::int64_t>(static_cast<double>(r.t_mono_ns - t0) / opt.speed));
      std::this_thread::sleep_until(due);
    }
    switch (r.type) {
      case record::RecordType::raw_chunk:
        if (r.source < channels.size() && channels[r.source])
          channels[r.source]->on_chunk(drivers::RxChunk{std::span<const std::uint8_t>(r.payload), r.t_mono_ns});
        else
          ++unknown_sources;
        break;
      case record::RecordType::pps_edge:
        if (auto p = record::decode_pps(r.payload)) utc.on_pps_edge(p->time_ns);
        break;
      case record::RecordType::marker: {
        const std::string_view text(reinterpret_cast<const char*>(r.payload.data()), r.payload.size());
        if (text == record::kStreamBreakMarker) {  // the live transport was reopened here
          if (r.source < channels.size() && channels[r.source]) channels[r.source]->on_stream_break();
          break;
        }
        if (auto req = parse_command_marker(text))
          if (auto body = engine_command_for(*req)) {
            engine.on_command(EngineCommand{++commands, nav::Time{r.t_mono_ns}, *body});
          }
        break;
      }
    }
  }
  for (auto& c : channels)
    if (c) c->on_stream_break();
  for (const record::LogDamage& d : reader.damage()) log::warn("replay: {}", record::describe(d));
  if (unknown_sources) log::warn("replay: {} chunks from sources the recorded configuration does not have", unknown_sources);
  const std::string text = summary(engine, reader, sink.imu(), commands).dump(2) + "\n";
  if (opt.json_out.empty()) {
    std::fwrite(text.data(), 1, text.size(), stdout);
  } else {
    std::ofstream(opt.json_out) << text;
  }
  return 0;
}

}  // namespace navd
