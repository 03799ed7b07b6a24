// SPDX-License-Identifier: Apache-2.0
#include "daemon/app/replay.hpp"

#include <chrono>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <iostream>
#include <thread>

#include <nlohmann/json.hpp>

#include "daemon/app/command_mapping.hpp"
#include "daemon/app/start_marker.hpp"
#include "daemon/app/state_marker.hpp"
#include "daemon/bridge/ship_pose_store.hpp"
#include "daemon/config/config_loader.hpp"
#include "daemon/control/status_builder.hpp"
#include "daemon/core/nav_engine.hpp"
#include "daemon/core/nav_thread.hpp"
#include "daemon/core/sensor_channel.hpp"
#include "daemon/log/log.hpp"
#include "daemon/output/step_outputs.hpp"
#include "daemon/record/log_reader.hpp"
#include "protocol/status_json.hpp"

namespace navd {

namespace {

/// How far into the first file a version-2 checkpoint is looked for: the navigation thread copies
/// its state at its first checkpoint point after the recording started (milliseconds later), so
/// the marker follows the first few records of the file.
constexpr std::int64_t kCheckpointLookAheadNs = 5'000'000'000;

/// Feeds the engine directly, as the navigation thread does, and tells the hooks.
class FeedSink final : public NavInputSink {
 public:
  FeedSink(NavEngine& engine, ReplayHooks& hooks) : engine_(engine), hooks_(hooks) {}
  bool push_imu(const ImuInput& in) override {
    ++imu_;
    if (!engine_.on_imu(in)) return true;  // already in the checkpoint the replay resumed from
    if (hooks_.after_imu) hooks_.after_imu(in, engine_);
    return true;
  }
  bool push_aiding(const AidingInput& in) override {
    engine_.on_aiding(in);
    return true;
  }
  std::uint64_t imu() const { return imu_; }

 private:
  NavEngine& engine_;
  ReplayHooks& hooks_;
  std::uint64_t imu_ = 0;
};

nlohmann::json summary_json(const NavEngine& e) {
  NavSnapshot s;
  e.fill(s);
  const DaemonHealth none;
  return protocol::to_json(build_status(s, none));
}

std::string_view marker_text(const record::LogRecord& r) {
  return {reinterpret_cast<const char*>(r.payload.data()), r.payload.size()};
}

/// The files, their sizes (for progress), the reader past its first record, the configuration.
struct OpenedRecording {
  std::vector<std::uint64_t> file_start;
  std::uint64_t total_bytes = 0;
  std::unique_ptr<record::LogReader> reader;
  std::optional<record::LogEntry> first;
  std::optional<DaemonConfig> cfg;
};

OpenedRecording open_recording(const std::vector<std::string>& files, const std::string& config_path,
                               ReplayFeedResult& res) {
  OpenedRecording o;
  const std::vector<std::string> paths = expand_recording_paths(files);
  for (const std::string& f : paths) {
    o.file_start.push_back(o.total_bytes);
    std::error_code ec;
    const auto n = std::filesystem::file_size(f, ec);
    o.total_bytes += ec ? 0 : n;
  }
  o.reader = std::make_unique<record::LogReader>(paths);
  o.first = o.reader->next();
  if (!o.first || !o.reader->header()) {
    for (const record::LogDamage& d : o.reader->damage()) log::error("replay: {}", record::describe(d));
    log::error("replay: nothing readable in the given files");
    res.damage = o.reader->damage();
    res.exit_code = 1;
    return o;
  }
  ConfigResult cr = config_path.empty() ? parse_config(o.reader->header()->config_text, "recorded configuration")
                                        : load_config(config_path);
  if (!cr.config) {
    for (const ConfigError& e : cr.errors) log::error("replay: {}", e.to_string());
    res.exit_code = 78;
    return o;
  }
  o.cfg = *cr.config;
  return o;
}

/// The records before the first one to feed: the first file's opening up to its exact checkpoint
/// (when it has one within kCheckpointLookAheadNs), and the checkpoint found there: that one, else
/// a version-1 marker of the file's prologue.
struct Opening {
  std::deque<record::LogEntry> records;  ///< in order, the checkpoints left out
  std::optional<ParsedStateMarker> checkpoint;
};

Opening read_opening(record::LogReader& reader, record::LogEntry first) {
  Opening o;
  std::map<std::uint64_t, std::pair<std::size_t, nav::NavigatorState>> cuts;  // id: records before it, state
  const std::size_t file = first.file_index;
  const std::int64_t t0 = first.record.t_mono_ns;
  for (std::optional<record::LogEntry> e = std::move(first); e; e = reader.next()) {
    const record::LogRecord& r = e->record;
    if (e->file_index != file) {  // a later file's checkpoints are for a replay starting there
      o.records.push_back(std::move(*e));
      break;
    }
    if (r.type == record::RecordType::marker) {
      std::string error;
      if (auto cut = parse_cut_marker(marker_text(r), &error)) {
        cuts[cut->id] = {o.records.size(), std::move(cut->channels)};
        continue;
      }
      if (auto st = parse_state_marker_full(marker_text(r), &error)) {
        const bool exact = st->version >= 2;
        if (exact || !o.checkpoint) o.checkpoint = std::move(st);
        if (!exact) continue;
        // The records before its cut are in the state (the channels' part is the cut's).
        if (const auto it = o.checkpoint->cut_id ? cuts.find(*o.checkpoint->cut_id) : cuts.end(); it != cuts.end()) {
          o.records.erase(o.records.begin(), o.records.begin() + static_cast<std::ptrdiff_t>(it->second.first));
          if (o.checkpoint->exact && o.checkpoint->exact->channels.integers.empty())
            o.checkpoint->exact->channels = std::move(it->second.second);
        } else if (o.checkpoint->cut_id && o.checkpoint->exact) {
          o.checkpoint->exact.reset();  // the state of another file's cut
          o.checkpoint->exact_error = "its cut marker is not in this file";
        }
        break;
      }
      if (!error.empty()) log::warn("replay: a checkpoint marker that cannot be read ({}): ignored", error);
    }
    const bool last = r.t_mono_ns - t0 > kCheckpointLookAheadNs;
    o.records.push_back(std::move(*e));
    if (last) break;
  }
  return o;
}

/// One record through the channels, the clock model or the engine, as live.
class RecordFeeder {
 public:
  RecordFeeder(const DaemonConfig& cfg, NavEngine& engine, ReplayHooks& hooks)
      : cfg_(cfg), utc_(cfg.clock), engine_(engine), sink_(engine, hooks) {
    make_channels();
  }
  /// The channels' state (names "channel.<index>."), as the I/O thread saves it at a cut.
  void save_channels(nav::NavigatorState& out) {
    out = nav::NavigatorState{};
    nav::StateWriter w(out);
    utc_.visit_state(w, "utc.");
    for (std::size_t i = 0; i < channels_.size(); ++i)
      if (channels_[i]) channels_[i]->visit_state(w, "channel." + std::to_string(i) + ".");
  }
  /// False with `error` (the channels then start afresh) when the values do not fit.
  bool restore_channels(const nav::NavigatorState& in, std::string& error) {
    try {
      nav::StateReader r(in);
      utc_.visit_state(r, "utc.");
      for (std::size_t i = 0; i < channels_.size(); ++i)
        if (channels_[i]) channels_[i]->visit_state(r, "channel." + std::to_string(i) + ".");
      r.check_all_read();
      return true;
    } catch (const std::invalid_argument& e) {
      error = e.what();
      utc_ = UtcClock(cfg_.clock);
      make_channels();
      return false;
    }
  }
  void feed(const record::LogRecord& r, ReplayFeedResult& res) {
    switch (r.type) {
      case record::RecordType::raw_chunk:
        if (r.source < channels_.size() && channels_[r.source])
          channels_[r.source]->on_chunk(drivers::RxChunk{std::span<const std::uint8_t>(r.payload), r.t_mono_ns});
        else
          ++res.unknown_sources;
        break;
      case record::RecordType::pps_edge:
        if (auto p = record::decode_pps(r.payload)) utc_.on_pps_edge(p->time_ns);
        break;
      case record::RecordType::marker: on_marker(r, res); break;
    }
  }
  void finish() {
    for (auto& c : channels_)
      if (c) c->on_stream_break();
  }
  std::uint64_t imu() const { return sink_.imu(); }

 private:
  void on_marker(const record::LogRecord& r, ReplayFeedResult& res) {
    const std::string_view text = marker_text(r);
    if (text == record::kStreamBreakMarker) {  // the live transport was reopened here
      if (r.source < channels_.size() && channels_[r.source]) channels_[r.source]->on_stream_break();
      ++res.stream_breaks;
      return;
    }
    // A later checkpoint (a rotated file's) is only for a replay starting at that file.
    if (text.substr(0, 6) == "state " || text.substr(0, 10) == "state-cut ") return;
    if (auto req = parse_command_marker(text))
      if (auto body = engine_command_for(*req)) engine_.on_command(EngineCommand{++res.commands, nav::Time{r.t_mono_ns}, *body});
  }

  void make_channels() {
    channels_.clear();
    channels_.resize(cfg_.sensors.size());
    for (std::size_t i = 0; i < cfg_.sensors.size(); ++i)
      if (cfg_.sensors[i].enabled)
        channels_[i] =
            std::make_unique<SensorChannel>(static_cast<SensorIndex>(i), cfg_.sensors[i], cfg_, utc_, sink_, &ships_);
  }

  const DaemonConfig& cfg_;
  UtcClock utc_;
  NavEngine& engine_;
  FeedSink sink_;
  ShipPoseStore ships_;  // the ship_pose sensor's samples, for the USBL's ship-relative fixes (as live)
  std::vector<std::unique_ptr<SensorChannel>> channels_;
};

/// Continues from the opening's checkpoint: exactly from a version-2 one, else (version 1, or a
/// version 2 this navd cannot use) from its nominal state and sigmas (the samples before it ignored).
void resume_from(const Opening& o, NavEngine& engine, RecordFeeder& feeder) {
  if (!o.checkpoint) return;
  const ParsedStateMarker& m = *o.checkpoint;
  std::string why = m.exact_error;
  if (m.exact) {
    if (engine.restore_state(*m.exact, why)) {
      log::info("replay: continuing from the recording's checkpoint (its exact state) at t = {} ns", m.initial.t.ns);
      std::string clock_error;
      if (m.exact->channels.integers.empty() && m.exact->channels.reals.empty())
        log::warn("replay: the checkpoint has no clock model: the IMU times are fitted afresh (not exact)");
      else if (!feeder.restore_channels(m.exact->channels, clock_error))
        log::warn("replay: the checkpoint's clock model does not fit ({}): the IMU times are fitted afresh", clock_error);
      return;
    }
  }
  if (m.version >= 2)
    log::warn("replay: the checkpoint's exact state is not usable ({}): from its nominal state and sigmas instead", why);
  engine.resume(m.initial);
}

}  // namespace

std::vector<std::string> expand_recording_paths(const std::vector<std::string>& in) {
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

ReplayFeedResult replay_feed(const std::vector<std::string>& files, const std::string& config_path,
                             ReplayHooks& hooks) {
  ReplayFeedResult res;
  OpenedRecording rec = open_recording(files, config_path, res);
  if (res.exit_code != 0) return res;
  const DaemonConfig& cfg = *rec.cfg;
  record::LogReader& reader = *rec.reader;

  // The engine is built at the first record: a start marker may carry the calibration navd ran with.
  nav::DvlCalibration start_cal = cfg.uncalibrated_prior;
  if (rec.first->record.type == record::RecordType::marker)
    if (auto c = parse_start_marker(marker_text(rec.first->record))) start_cal = *c;
  NavEngine engine(cfg, start_cal);
  if (hooks.engine_ready) hooks.engine_ready(engine, cfg);
  RecordFeeder feeder(cfg, engine, hooks);

  Opening opening = read_opening(reader, std::move(*rec.first));
  resume_from(opening, engine, feeder);
  const std::function<void(nav::NavigatorState&)> save_channels = [&](nav::NavigatorState& out) {
    feeder.save_channels(out);
  };
  const auto feed = [&](const record::LogEntry& e) {
    if (hooks.at_record_boundary) hooks.at_record_boundary(save_channels);
    if (hooks.before_record) hooks.before_record(e.record.t_mono_ns);
    if (hooks.progress && (reader.records_read() & 4095u) == 0 && e.file_index < rec.file_start.size())
      hooks.progress(rec.file_start[e.file_index] + e.offset, rec.total_bytes);
    feeder.feed(e.record, res);
  };
  for (const record::LogEntry& e : opening.records) feed(e);
  opening.records.clear();
  while (std::optional<record::LogEntry> e = reader.next()) feed(*e);
  feeder.finish();
  if (hooks.progress) hooks.progress(rec.total_bytes, rec.total_bytes);
  if (hooks.finished) hooks.finished(engine);
  res.total_bytes = rec.total_bytes;
  res.records = reader.records_read();
  res.imu_samples = feeder.imu();
  res.damage = reader.damage();
  return res;
}

namespace {

/// run_replay's outputs: the first output's NMEA stream (optional) and pacing.
struct ReplayOutputs {
  std::ofstream nmea_file;
  std::optional<StepOutputs> outputs;
  NavSnapshot snap;
  nlohmann::json final_json;
  std::chrono::steady_clock::time_point wall0;
  std::optional<std::int64_t> t0;
};

ReplayHooks replay_hooks(const ReplayOptions& opt, ReplayOutputs& o) {
  ReplayHooks hooks;
  const bool nmea = o.nmea_file.is_open();
  hooks.engine_ready = [&o, nmea](NavEngine&, const DaemonConfig& cfg) {
    if (nmea) o.outputs.emplace(std::vector<NmeaOutputOptions>{cfg.outputs.empty() ? NmeaOutputOptions{} : cfg.outputs.front()});
    o.wall0 = std::chrono::steady_clock::now();
  };
  // The NMEA stream after every IMU step as the navigation thread composes it, on the
  // recording's time base.
  hooks.after_imu = [&o](const ImuInput& in, NavEngine& engine) {
    if (!o.outputs) return;
    compose_step(engine, in, o.snap, *o.outputs, [&](std::size_t, const NmeaBatch& b) {
      o.nmea_file.write(b.text.data(), static_cast<std::streamsize>(b.text.size()));
    });
  };
  if (opt.speed > 0) {
    hooks.before_record = [&o, speed = opt.speed](std::int64_t t_mono_ns) {
      if (!o.t0) o.t0 = t_mono_ns;
      const auto due = o.wall0 + std::chrono::nanoseconds(static_cast<std::int64_t>(static_cast<double>(t_mono_ns - *o.t0) / speed));
      std::this_thread::sleep_until(due);
    };
  }
  hooks.finished = [&o](const NavEngine& engine) { o.final_json = summary_json(engine); };
  return hooks;
}

void write_summary(const ReplayOptions& opt, const ReplayFeedResult& res, const nlohmann::json& final_json) {
  nlohmann::json j;
  j["records"] = res.records;
  j["imu_samples"] = res.imu_samples;
  j["commands"] = res.commands;
  j["stream_breaks"] = res.stream_breaks;
  nlohmann::json dmg = nlohmann::json::array();
  for (const record::LogDamage& d : res.damage) dmg.push_back(record::describe(d));
  j["damage"] = dmg;
  j["final"] = final_json;
  const std::string out = j.dump(2) + "\n";
  if (opt.json_out.empty()) {
    std::fwrite(out.data(), 1, out.size(), stdout);
  } else {
    std::ofstream(opt.json_out) << out;
  }
}

}  // namespace

int run_replay(const ReplayOptions& opt) {
  ReplayOutputs o;
  if (!opt.nmea_out.empty()) {
    o.nmea_file.open(opt.nmea_out, std::ios::binary | std::ios::trunc);
    if (!o.nmea_file) {
      log::error("replay: cannot write {}", opt.nmea_out);
      return 1;
    }
  }
  ReplayHooks hooks = replay_hooks(opt, o);
  const ReplayFeedResult res = replay_feed(opt.files, "", hooks);
  if (res.exit_code != 0) return res.exit_code;
  for (const record::LogDamage& d : res.damage) log::warn("replay: {}", record::describe(d));
  if (res.unknown_sources)
    log::warn("replay: {} chunks from sources the recorded configuration does not have", res.unknown_sources);
  write_summary(opt, res, o.final_json);
  return 0;
}

}  // namespace navd
