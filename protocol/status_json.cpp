#include "protocol/status_json.hpp"

#include <cmath>

#include "protocol/json_reader.hpp"
#include "protocol/parameters.hpp"

namespace navd::protocol {

using nlohmann::json;

namespace {

json to_json(const Position& p) {
  return {{"lat_deg", number_or_null(p.lat_deg)}, {"lon_deg", number_or_null(p.lon_deg)}, {"h_m", number_or_null(p.h_m)}};
}
void read(JsonReader r, Position& p) {
  r.number("lat_deg", p.lat_deg);
  r.number("lon_deg", p.lon_deg);
  r.number("h_m", p.h_m);
}

json to_json(const Attitude& a) {
  return {{"roll_deg", number_or_null(a.roll_deg)},
          {"pitch_deg", number_or_null(a.pitch_deg)},
          {"heading_deg", number_or_null(a.heading_deg)}};
}
void read(JsonReader r, Attitude& a) {
  r.number("roll_deg", a.roll_deg);
  r.number("pitch_deg", a.pitch_deg);
  r.number("heading_deg", a.heading_deg);
}

void read(JsonReader r, CalibrationValues& v) {
  r.vec3("misalignment_deg", v.misalignment_deg);
  r.number("scale_factor", v.scale_factor);
}

json to_json(const CalibrationParameter& p) {
  return {{"name", p.name},
          {"unit", p.unit},
          {"estimate", number_or_null(p.estimate)},
          {"sigma", number_or_null(p.sigma)},
          {"prior_sigma", number_or_null(p.prior_sigma)},
          {"threshold", number_or_null(p.threshold)},
          {"information_ratio", number_or_null(p.information_ratio)},
          {"spread", number_or_null(p.spread)},
          {"required", p.required},
          {"excluded", p.excluded},
          {"verdict", p.verdict}};
}
void read(JsonReader r, CalibrationParameter& p) {
  r.string("name", p.name);
  r.string("unit", p.unit);
  r.number("estimate", p.estimate);
  r.number("sigma", p.sigma);
  r.number("prior_sigma", p.prior_sigma);
  r.number("threshold", p.threshold);
  r.number("information_ratio", p.information_ratio);
  r.number("spread", p.spread);
  r.boolean("required", p.required);
  r.boolean("excluded", p.excluded);
  r.string("verdict", p.verdict);
}

json to_json(const Manoeuvre& m) {
  return {{"elapsed_s", number_or_null(m.elapsed_s)},
          {"collecting_s", number_or_null(m.collecting_s)},
          {"distance_m", number_or_null(m.distance_m)},
          {"speed_mps", number_or_null(m.speed_mps)},
          {"heading_turned_deg", number_or_null(m.heading_turned_deg)},
          {"port_turned_deg", number_or_null(m.port_turned_deg)},
          {"starboard_turned_deg", number_or_null(m.starboard_turned_deg)},
          {"loops", number_or_null(m.loops)},
          {"straight_legs", m.straight_legs},
          {"min_speed_mps", number_or_null(m.min_speed_mps)},
          {"max_speed_mps", number_or_null(m.max_speed_mps)},
          {"gaps", m.gaps}};
}
void read(JsonReader r, Manoeuvre& m) {
  r.number("elapsed_s", m.elapsed_s);
  r.number("collecting_s", m.collecting_s);
  r.number("distance_m", m.distance_m);
  r.number("speed_mps", m.speed_mps);
  r.number("heading_turned_deg", m.heading_turned_deg);
  r.number("port_turned_deg", m.port_turned_deg);
  r.number("starboard_turned_deg", m.starboard_turned_deg);
  r.number("loops", m.loops);
  r.integer("straight_legs", m.straight_legs);
  r.number("min_speed_mps", m.min_speed_mps);
  r.number("max_speed_mps", m.max_speed_mps);
  r.integer("gaps", m.gaps);
}

json optional_text(const std::optional<std::string>& s) { return s ? json(*s) : json(); }

/// A number where null means "not applicable": kept as 0 so the struct compares equal.
void number_or_zero(JsonReader& r, const char* key, double& out) {
  double v = 0.0;
  r.number(key, v);
  out = std::isnan(v) ? 0.0 : v;
}

json to_json(const StoreEntry& e) {
  json names = json::array();
  for (std::size_t i = 0; i < 4; ++i)
    if (e.parameters[i]) names.push_back(kParameterNames[i]);
  json window, manoeuvre;
  if (e.has_window)
    window = {{"start_utc", optional_text(e.window_start_utc)},
              {"end_utc", optional_text(e.window_end_utc)},
              {"start_t_s", e.window_start_utc ? json() : number_or_null(e.window_start_t_s)},
              {"end_t_s", e.window_end_utc ? json() : number_or_null(e.window_end_t_s)}};
  if (e.has_manoeuvre)
    manoeuvre = {{"distance_m", number_or_null(e.distance_m)},
                 {"duration_s", number_or_null(e.duration_s)},
                 {"loops", number_or_null(e.loops)}};
  return {{"accepted_utc", optional_text(e.accepted_utc)},
          {"accepted_unix_s", e.accepted_unix_s},
          {"source", e.source},
          {"parameters", std::move(names)},
          {"calibration", to_json(e.calibration)},
          {"sigma", to_json(e.sigma)},
          {"window", std::move(window)},
          {"manoeuvre", std::move(manoeuvre)}};
}
void read(JsonReader r, StoreEntry& e) {
  r.optional_string("accepted_utc", e.accepted_utc);
  r.integer("accepted_unix_s", e.accepted_unix_s);
  r.string("source", e.source);
  if (const json* names = r.array("parameters")) {
    e.parameters = {false, false, false, false};
    for (const json& n : *names) {
      const auto i = n.is_string() ? parameter_index(n.get<std::string>()) : std::nullopt;
      if (!i) {
        r.fail("parameters", "expected names among alpha, beta, gamma, k, got " + dump_compact(n));
        return;
      }
      e.parameters[static_cast<std::size_t>(*i)] = true;
    }
  }
  read(r.object("calibration"), e.calibration);
  read(r.object("sigma"), e.sigma);
  e.has_window = r.has("window") && r.value()["window"].is_object();
  if (e.has_window) {
    JsonReader w = r.object("window");
    w.optional_string("start_utc", e.window_start_utc);
    w.optional_string("end_utc", e.window_end_utc);
    number_or_zero(w, "start_t_s", e.window_start_t_s);
    number_or_zero(w, "end_t_s", e.window_end_t_s);
  }
  e.has_manoeuvre = r.has("manoeuvre") && r.value()["manoeuvre"].is_object();
  if (e.has_manoeuvre) {
    JsonReader m = r.object("manoeuvre");
    number_or_zero(m, "distance_m", e.distance_m);
    number_or_zero(m, "duration_s", e.duration_s);
    number_or_zero(m, "loops", e.loops);
  }
}

json to_json(const StoreInfo& s) {
  json entries = json::array();
  for (const StoreEntry& e : s.entries) entries.push_back(to_json(e));
  return {{"loaded", s.loaded},
          {"message", s.message},
          {"accepted_unix_s", s.accepted_unix_s},
          {"history", s.history},
          {"entries", std::move(entries)}};
}
void read(JsonReader r, StoreInfo& s) {
  r.boolean("loaded", s.loaded);
  r.string("message", s.message);
  r.integer("accepted_unix_s", s.accepted_unix_s);
  r.count("history", s.history);
  s.entries.clear();
  // Optional: telemetry recorded before navd sent the entries has none.
  if (r.has("entries"))
    if (const json* a = r.array("entries"))
      for (std::size_t i = 0; i < a->size() && r.ok(); ++i) read(r.element("entries", (*a)[i], i), s.entries.emplace_back());
}

json to_json(const CalibrationInfo& c) {
  json params = json::array();
  for (const CalibrationParameter& p : c.parameters) params.push_back(to_json(p));
  return {{"mode", c.mode},
          {"state", c.state},
          {"reason", c.reason},
          {"paused", c.paused},
          {"started_t_s", number_or_null(c.started_t_s)},
          {"progress", number_or_null(c.progress)},
          {"convergence_time_s", number_or_null(c.convergence_time_s)},
          {"generation", c.generation},
          {"weakest", c.weakest},
          {"instruction", {{"code", c.instruction.code}, {"text", c.instruction.text}}},
          {"manoeuvre", to_json(c.manoeuvre)},
          {"parameters", std::move(params)},
          {"estimate", to_json(c.estimate)},
          {"sigma", to_json(c.sigma)},
          {"stored", to_json(c.stored)},
          {"stored_sigma", to_json(c.stored_sigma)},
          {"store", to_json(c.store)}};
}
void read(JsonReader r, CalibrationInfo& c) {
  r.string("mode", c.mode);
  r.string("state", c.state);
  r.string("reason", c.reason);
  r.boolean("paused", c.paused);
  r.number("started_t_s", c.started_t_s);
  r.number("progress", c.progress);
  r.number("convergence_time_s", c.convergence_time_s);
  r.count("generation", c.generation);
  r.string("weakest", c.weakest);
  JsonReader ins = r.object("instruction");
  ins.string("code", c.instruction.code);
  ins.string("text", c.instruction.text);
  read(r.object("manoeuvre"), c.manoeuvre);
  c.parameters.clear();
  if (const json* a = r.array("parameters")) {
    for (std::size_t i = 0; i < a->size() && r.ok(); ++i) read(r.element("parameters", (*a)[i], i), c.parameters.emplace_back());
  }
  read(r.object("estimate"), c.estimate);
  read(r.object("sigma"), c.sigma);
  read(r.object("stored"), c.stored);
  read(r.object("stored_sigma"), c.stored_sigma);
  read(r.object("store"), c.store);
}

json to_json(const SensorStatus& s) {
  json rejects = json::object();
  for (const auto& [reason, n] : s.rejects) rejects[reason] = n;
  return {{"name", s.name},
          {"kind", s.kind},
          {"protocol", s.protocol},
          {"state", s.state},
          {"rate_hz", number_or_null(s.rate_hz)},
          {"age_s", number_or_null(s.age_s)},
          {"stale", s.stale},
          {"messages", s.messages},
          {"bytes", s.bytes},
          {"reopens", s.reopens},
          {"rejects", std::move(rejects)},
          {"queue_overflows", s.queue_overflows},
          {"altitude_m", s.altitude_m >= 0.0 ? number_or_null(s.altitude_m) : json()},
          {"bottom_lock", s.bottom_lock}};
}
void read(JsonReader r, SensorStatus& s) {
  r.string("name", s.name);
  r.string("kind", s.kind);
  r.string("protocol", s.protocol);
  r.string("state", s.state);
  r.number("rate_hz", s.rate_hz);
  r.number("age_s", s.age_s);
  r.boolean("stale", s.stale);
  r.count("messages", s.messages);
  r.count("bytes", s.bytes);
  r.count("reopens", s.reopens);
  JsonReader rejects = r.object("rejects");
  s.rejects.clear();
  if (rejects.ok()) {
    for (const auto& item : rejects.value().items()) {
      std::uint64_t n = 0;
      rejects.count(item.key().c_str(), n);
      s.rejects.emplace_back(item.key(), n);
    }
  }
  r.count("queue_overflows", s.queue_overflows);
  // Optional: telemetry recorded before navd sent them has neither.
  if (r.has("altitude_m")) {
    r.number("altitude_m", s.altitude_m);
    if (!(s.altitude_m >= 0.0)) s.altitude_m = -1.0;  // null or absurd: unknown
  }
  if (r.has("bottom_lock")) r.boolean("bottom_lock", s.bottom_lock);
}

json to_json(const AidingStatus& a) {
  return {{"kind", a.kind},
          {"seen", a.seen},
          {"status", a.status},
          {"nis", number_or_null(a.nis)},
          {"dof", a.dof},
          {"gate", number_or_null(a.gate)},
          {"age_s", number_or_null(a.age_s)},
          {"ever_accepted", a.ever_accepted},
          {"since_accepted_s", number_or_null(a.since_accepted_s)},
          {"rejected_streak_s", number_or_null(a.rejected_streak_s)},
          {"accepted", a.accepted},
          {"rejected", a.rejected}};
}
void read(JsonReader r, AidingStatus& a) {
  r.string("kind", a.kind);
  r.boolean("seen", a.seen);
  r.string("status", a.status);
  r.number("nis", a.nis);
  r.integer("dof", a.dof);
  r.number("gate", a.gate);
  r.number("age_s", a.age_s);
  r.boolean("ever_accepted", a.ever_accepted);
  r.number("since_accepted_s", a.since_accepted_s);
  r.number("rejected_streak_s", a.rejected_streak_s);
  r.count("accepted", a.accepted);
  r.count("rejected", a.rejected);
}

json to_json(const TimeSyncStatus& t) {
  return {{"state", t.state},
          {"offset_s", number_or_null(t.offset_s)},
          {"jitter_s", number_or_null(t.jitter_s)},
          {"imu_drift_ppm", number_or_null(t.imu_drift_ppm)},
          {"pps_edges", t.pps_edges},
          {"pps_unlabelled", t.pps_unlabelled},
          {"seconds_without_edge", t.seconds_without_edge},
          {"pps_rejected", t.pps_rejected},
          {"imu_gaps", t.imu_gaps},
          {"imu_lost_samples", t.imu_lost_samples},
          {"imu_counter_resets", t.imu_counter_resets}};
}
void read(JsonReader r, TimeSyncStatus& t) {
  r.string("state", t.state);
  r.number("offset_s", t.offset_s);
  r.number("jitter_s", t.jitter_s);
  r.number("imu_drift_ppm", t.imu_drift_ppm);
  r.count("pps_edges", t.pps_edges);
  r.count("pps_unlabelled", t.pps_unlabelled);
  r.count("seconds_without_edge", t.seconds_without_edge);
  r.count("pps_rejected", t.pps_rejected);
  r.count("imu_gaps", t.imu_gaps);
  r.count("imu_lost_samples", t.imu_lost_samples);
  r.count("imu_counter_resets", t.imu_counter_resets);
}

json to_json(const OutputStatus& o) {
  return {{"name", o.name},         {"sink", o.sink},   {"endpoint", o.endpoint},
          {"clients", o.clients},   {"sentences", o.sentences}, {"bytes", o.bytes},
          {"dropped_clients", o.dropped_clients}, {"errors", o.errors}};
}
void read(JsonReader r, OutputStatus& o) {
  r.string("name", o.name);
  r.string("sink", o.sink);
  r.string("endpoint", o.endpoint);
  r.count("clients", o.clients);
  r.count("sentences", o.sentences);
  r.count("bytes", o.bytes);
  r.count("dropped_clients", o.dropped_clients);
  r.count("errors", o.errors);
}

json to_json(const RecordingStatus& rec) {
  return {{"active", rec.active}, {"file", rec.file}, {"bytes", rec.bytes}, {"records", rec.records}, {"dropped", rec.dropped}};
}
void read(JsonReader r, RecordingStatus& rec) {
  r.boolean("active", rec.active);
  r.string("file", rec.file);
  r.count("bytes", rec.bytes);
  r.count("records", rec.records);
  r.count("dropped", rec.dropped);
}

json to_json(const Counters& c) {
  return {{"imu_samples", c.imu_samples},
          {"imu_rejected", c.imu_rejected},
          {"imu_queue_overflows", c.imu_queue_overflows},
          {"aiding_queue_overflows", c.aiding_queue_overflows},
          {"imu_gaps", c.imu_gaps},
          {"position_resets", c.position_resets},
          {"numerical_resets", c.numerical_resets},
          {"nav_steps", c.nav_steps},
          {"step_time_max_us", number_or_null(c.step_time_max_us)}};
}
void read(JsonReader r, Counters& c) {
  r.count("imu_samples", c.imu_samples);
  r.count("imu_rejected", c.imu_rejected);
  r.count("imu_queue_overflows", c.imu_queue_overflows);
  r.count("aiding_queue_overflows", c.aiding_queue_overflows);
  r.count("imu_gaps", c.imu_gaps);
  r.count("position_resets", c.position_resets);
  r.count("numerical_resets", c.numerical_resets);
  r.count("nav_steps", c.nav_steps);
  r.number("step_time_max_us", c.step_time_max_us);
}

template <class T>
json array_json(const std::vector<T>& v) {
  json a = json::array();
  for (const T& e : v) a.push_back(to_json(e));
  return a;
}

template <class T>
void read_array(JsonReader& r, const char* key, std::vector<T>& out) {
  out.clear();
  const json* a = r.array(key);
  if (a == nullptr) return;
  for (std::size_t i = 0; i < a->size() && r.ok(); ++i) read(r.element(key, (*a)[i], i), out.emplace_back());
}

}  // namespace

json to_json(const CalibrationValues& v) {
  return {{"misalignment_deg", vec3_json(v.misalignment_deg)}, {"scale_factor", number_or_null(v.scale_factor)}};
}

json to_json(const Status& s) {
  json warnings = json::array();
  for (const std::string& w : s.warnings) warnings.push_back(w);
  return {{"protocol", s.protocol},
          {"phase", s.phase},
          {"mode", s.mode},
          {"t_s", number_or_null(s.t_s)},
          {"utc", s.utc ? json(*s.utc) : json()},
          {"uptime_s", number_or_null(s.uptime_s)},
          {"position", to_json(s.position)},
          {"sigma_position_ned_m", vec3_json(s.sigma_position_ned_m)},
          {"velocity_ned_mps", vec3_json(s.velocity_ned_mps)},
          {"sigma_velocity_ned_mps", vec3_json(s.sigma_velocity_ned_mps)},
          {"speed_mps", number_or_null(s.speed_mps)},
          {"course_deg", number_or_null(s.course_deg)},
          {"attitude", to_json(s.attitude)},
          {"sigma_attitude_deg", vec3_json(s.sigma_attitude_deg)},
          {"calibration", to_json(s.calibration)},
          {"sensors", array_json(s.sensors)},
          {"aiding", array_json(s.aiding)},
          {"time_sync", to_json(s.time_sync)},
          {"outputs", array_json(s.outputs)},
          {"recording", to_json(s.recording)},
          {"counters", to_json(s.counters)},
          {"warnings", std::move(warnings)}};
}

Result<Status> parse_status(const json& j) {
  Status s;
  JsonReader r(j);
  r.string("protocol", s.protocol);
  if (r.ok() && s.protocol != kVersion) r.fail("protocol", "unsupported version \"" + s.protocol + "\" (expected " + kVersion + ")");
  r.string("phase", s.phase);
  r.string("mode", s.mode);
  r.number("t_s", s.t_s);
  r.optional_string("utc", s.utc);
  r.number("uptime_s", s.uptime_s);
  read(r.object("position"), s.position);
  r.vec3("sigma_position_ned_m", s.sigma_position_ned_m);
  r.vec3("velocity_ned_mps", s.velocity_ned_mps);
  r.vec3("sigma_velocity_ned_mps", s.sigma_velocity_ned_mps);
  r.number("speed_mps", s.speed_mps);
  r.number("course_deg", s.course_deg);
  read(r.object("attitude"), s.attitude);
  r.vec3("sigma_attitude_deg", s.sigma_attitude_deg);
  read(r.object("calibration"), s.calibration);
  read_array(r, "sensors", s.sensors);
  read_array(r, "aiding", s.aiding);
  read(r.object("time_sync"), s.time_sync);
  read_array(r, "outputs", s.outputs);
  read(r.object("recording"), s.recording);
  read(r.object("counters"), s.counters);
  s.warnings.clear();
  if (const json* w = r.array("warnings")) {
    for (std::size_t i = 0; i < w->size(); ++i) {
      if (!(*w)[i].is_string()) {
        r.fail("warnings", "expected strings");
        break;
      }
      s.warnings.push_back((*w)[i].get<std::string>());
    }
  }
  if (!r.ok()) return Result<Status>::failure(r.error());
  return Result<Status>::success(std::move(s));
}

}  // namespace navd::protocol
