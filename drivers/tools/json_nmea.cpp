#include "drivers/tools/json_nmea.hpp"

#include <fmt/format.h>

namespace drivers::tools {
namespace {

using nlohmann::json;

template <class T>
json opt(const std::optional<T>& v) {
  return v ? json(*v) : json(nullptr);
}

template <class T>
void put_if(json& j, const char* key, const std::optional<T>& v) {
  if (v) j[key] = *v;
}

void put_time(json& j, const std::optional<nmea::TimeOfDay>& t) {
  if (t) j["utc"] = utc_string(*t);
}

void put_date(json& j, const std::optional<nmea::Date>& d) {
  if (d) j["date"] = fmt::format("{:04d}-{:02d}-{:02d}", d->year, d->month, d->day);
}

void put_pos(json& j, const std::optional<nmea::LatLon>& p) {
  if (!p) return;
  j["lat_deg"] = p->lat_deg;
  j["lon_deg"] = p->lon_deg;
}

void put_char(json& j, const char* key, char c) {
  if (c != '\0') j[key] = std::string(1, c);
}

struct Visitor {
  json& j;
  void operator()(const nmea::Other&) const {}
  void operator()(const nmea::Gga& m) const {
    put_time(j, m.utc);
    put_pos(j, m.position);
    j["fix_quality"] = m.fix_quality;
    put_if(j, "satellites", m.satellites);
    put_if(j, "hdop", m.hdop);
    j["alt_msl_m"] = opt(m.alt_msl_m);
    put_if(j, "geoid_sep_m", m.geoid_sep_m);
    put_if(j, "dgps_age_s", m.dgps_age_s);
    put_if(j, "dgps_station", m.dgps_station);
  }
  void operator()(const nmea::Rmc& m) const {
    put_time(j, m.utc);
    j["valid"] = m.valid;
    put_pos(j, m.position);
    j["speed_mps"] = opt(m.speed_mps);
    j["course_deg"] = opt(m.course_deg);
    put_date(j, m.date);
    put_if(j, "mag_var_deg", m.mag_var_deg);
    put_char(j, "mode", m.mode);
    put_char(j, "nav_status", m.nav_status);
  }
  void operator()(const nmea::Gst& m) const {
    put_time(j, m.utc);
    put_if(j, "rms_m", m.rms_m);
    put_if(j, "sigma_major_m", m.sigma_major_m);
    put_if(j, "sigma_minor_m", m.sigma_minor_m);
    put_if(j, "orientation_deg", m.orientation_deg);
    put_if(j, "sigma_lat_m", m.sigma_lat_m);
    put_if(j, "sigma_lon_m", m.sigma_lon_m);
    put_if(j, "sigma_alt_m", m.sigma_alt_m);
  }
  void operator()(const nmea::Zda& m) const {
    put_time(j, m.utc);
    put_date(j, m.date);
    put_if(j, "zone_hours", m.zone_hours);
    put_if(j, "zone_minutes", m.zone_minutes);
  }
  void operator()(const nmea::Vtg& m) const {
    j["course_deg"] = opt(m.course_true_deg);
    put_if(j, "course_mag_deg", m.course_mag_deg);
    j["speed_mps"] = opt(m.speed_mps);
    put_char(j, "mode", m.mode);
  }
  void operator()(const nmea::Hdt& m) const { j["heading_deg"] = opt(m.heading_deg); }
  void operator()(const nmea::Dbt& m) const { j["depth_m"] = opt(m.depth_m); }
  void operator()(const nmea::Dpt& m) const {
    j["depth_m"] = opt(m.depth_m);
    put_if(j, "offset_m", m.offset_m);
    put_if(j, "max_range_m", m.max_range_m);
  }
  void operator()(const nmea::Pashr& m) const {
    put_time(j, m.utc);
    j["heading_deg"] = opt(m.heading_deg);
    j["roll_deg"] = opt(m.roll_deg);
    j["pitch_deg"] = opt(m.pitch_deg);
    put_if(j, "heave_m", m.heave_m);
    put_if(j, "roll_sigma_deg", m.roll_sigma_deg);
    put_if(j, "pitch_sigma_deg", m.pitch_sigma_deg);
    put_if(j, "heading_sigma_deg", m.heading_sigma_deg);
    put_if(j, "gnss_quality", m.gnss_quality);
    put_if(j, "ins_status", m.ins_status);
  }
};

}  // namespace

std::string utc_string(const nmea::TimeOfDay& t) {
  const std::int64_t s = t.ns / 1'000'000'000LL;
  const std::int64_t sub = t.ns % 1'000'000'000LL;
  if (sub % 1'000'000 == 0)
    return fmt::format("{:02d}:{:02d}:{:02d}.{:03d}", s / 3600, s / 60 % 60, s % 60, sub / 1'000'000);
  return fmt::format("{:02d}:{:02d}:{:02d}.{:09d}", s / 3600, s / 60 % 60, s % 60, sub);
}

json nmea_to_json(const nmea::Message& m, const nmea::Sentence& s) {
  json j;
  j["type"] = std::string(s.formatter);
  j["talker"] = std::string(s.talker);
  j["sentence"] = std::string(s.raw);
  std::visit(Visitor{j}, m);
  return j;
}

}  // namespace drivers::tools
