// SPDX-License-Identifier: Apache-2.0
#include "post/outputs.hpp"

#include <cmath>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "nav/angle_units.hpp"
#include "nav/rotation.hpp"

namespace post {

namespace {
using namespace nav::sx;

std::string utc_text(std::int64_t utc_ns) {
  return utc_ns == kUnknownUtc ? std::string() : fmt::format("{:.6f}", static_cast<double>(utc_ns) * 1e-9);
}
nav::Vec3 rpy_deg(const nav::Quat& q) { return nav::euler_from_dcm(q.toRotationMatrix()) * nav::kRadToDeg; }
double heading_deg(double yaw_deg) { return yaw_deg < 0 ? yaw_deg + 360.0 : yaw_deg; }
std::string close_check(std::ofstream& f, const std::string& path) {
  f.close();
  return f ? std::string() : path + ": write failed";
}
}  // namespace

CalibrationOut smoothed_calibration(const SmoothedNode& n) {
  const WholeState w = apply_error(n.fwd, n.dx);
  CalibrationOut c;
  for (int i = 0; i < 3; ++i) {
    c.misalignment_deg[i] = w.misalignment_rad(i) * nav::kRadToDeg;
    c.sigma_misalignment_deg[i] = n.sigma(kDvlMis + i) * nav::kRadToDeg;
  }
  c.scale_factor = w.scale_factor;
  c.sigma_scale_factor = n.sigma(kDvlScale);
  return c;
}

CalibrationOut forward_calibration(const SmoothedNode& n) {
  CalibrationOut c;
  for (int i = 0; i < 3; ++i) {
    c.misalignment_deg[i] = n.fwd.misalignment_rad(i) * nav::kRadToDeg;
    c.sigma_misalignment_deg[i] = n.sigma_fwd(kDvlMis + i) * nav::kRadToDeg;
  }
  c.scale_factor = n.fwd.scale_factor;
  c.sigma_scale_factor = n.sigma_fwd(kDvlScale);
  return c;
}

std::string write_trajectory_csv(const std::string& path, const std::vector<SmoothedNode>& nodes) {
  std::ofstream f(path, std::ios::trunc);
  if (!f) return path + ": cannot write";
  // sigma_tilt_*: the NED attitude error (roll and pitch sigmas mix them with the heading).
  f << "utc_unix_s,t_s,lat_deg,lon_deg,h_m,vn_mps,ve_mps,vd_mps,roll_deg,pitch_deg,heading_deg,"
       "sigma_n_m,sigma_e_m,sigma_d_m,sigma_vn_mps,sigma_ve_mps,sigma_vd_mps,sigma_tilt_n_deg,sigma_tilt_e_deg,"
       "sigma_heading_deg,"
       "fwd_lat_deg,fwd_lon_deg,fwd_h_m,fwd_vn_mps,fwd_ve_mps,fwd_vd_mps,fwd_roll_deg,fwd_pitch_deg,fwd_heading_deg,"
       "fwd_sigma_n_m,fwd_sigma_e_m,fwd_sigma_d_m,fwd_sigma_vn_mps,fwd_sigma_ve_mps,fwd_sigma_vd_mps,"
       "fwd_sigma_tilt_n_deg,fwd_sigma_tilt_e_deg,fwd_sigma_heading_deg,"
       "misalignment_alpha_deg,misalignment_beta_deg,misalignment_gamma_deg,scale_factor,"
       "sigma_misalignment_alpha_deg,sigma_misalignment_beta_deg,sigma_misalignment_gamma_deg,sigma_scale_factor,"
       "fwd_misalignment_alpha_deg,fwd_misalignment_beta_deg,fwd_misalignment_gamma_deg,fwd_scale_factor,"
       "fwd_sigma_misalignment_alpha_deg,fwd_sigma_misalignment_beta_deg,fwd_sigma_misalignment_gamma_deg,"
       "fwd_sigma_scale_factor\n";
  // Times to the microsecond, angles to 1e-6 deg: with waves the attitude turns by degrees per
  // second, so a millisecond of rounding is several times the smoothed tilt's sigma.
  for (const SmoothedNode& n : nodes) {
    const WholeState w = apply_error(n.fwd, n.dx);
    const nav::Vec3 a = rpy_deg(w.q_n_b), af = rpy_deg(n.fwd.q_n_b);
    const StateVec& s = n.sigma;
    const StateVec& sf = n.sigma_fwd;
    f << fmt::format("{},{:.6f},{:.9f},{:.9f},{:.4f},{:.4f},{:.4f},{:.4f},{:.6f},{:.6f},{:.6f},", utc_text(n.fwd.utc_unix_ns),
                     static_cast<double>(n.fwd.t_ns) * 1e-9, w.position.lat_rad * nav::kRadToDeg, w.position.lon_rad * nav::kRadToDeg,
                     w.position.h_m, w.v_n_mps(0), w.v_n_mps(1), w.v_n_mps(2), a(0), a(1), heading_deg(a(2)))
      << fmt::format("{:.4f},{:.4f},{:.4f},{:.5f},{:.5f},{:.5f},{:.7f},{:.7f},{:.7f},", s(kPos), s(kPos + 1), s(kPos + 2),
                     s(kVel), s(kVel + 1), s(kVel + 2), s(kAtt) * nav::kRadToDeg, s(kAtt + 1) * nav::kRadToDeg, s(kAtt + 2) * nav::kRadToDeg)
      << fmt::format("{:.9f},{:.9f},{:.4f},{:.4f},{:.4f},{:.4f},{:.6f},{:.6f},{:.6f},", n.fwd.position.lat_rad * nav::kRadToDeg,
                     n.fwd.position.lon_rad * nav::kRadToDeg, n.fwd.position.h_m, n.fwd.v_n_mps(0), n.fwd.v_n_mps(1),
                     n.fwd.v_n_mps(2), af(0), af(1), heading_deg(af(2)))
      << fmt::format("{:.4f},{:.4f},{:.4f},{:.5f},{:.5f},{:.5f},{:.7f},{:.7f},{:.7f},", sf(kPos), sf(kPos + 1), sf(kPos + 2),
                     sf(kVel), sf(kVel + 1), sf(kVel + 2), sf(kAtt) * nav::kRadToDeg, sf(kAtt + 1) * nav::kRadToDeg,
                     sf(kAtt + 2) * nav::kRadToDeg)
      << fmt::format("{:.5f},{:.5f},{:.5f},{:.7f},{:.5f},{:.5f},{:.5f},{:.7f},", w.misalignment_rad(0) * nav::kRadToDeg,
                     w.misalignment_rad(1) * nav::kRadToDeg, w.misalignment_rad(2) * nav::kRadToDeg, w.scale_factor,
                     s(kDvlMis) * nav::kRadToDeg, s(kDvlMis + 1) * nav::kRadToDeg, s(kDvlMis + 2) * nav::kRadToDeg, s(kDvlScale))
      << fmt::format("{:.5f},{:.5f},{:.5f},{:.7f},{:.5f},{:.5f},{:.5f},{:.7f}\n", n.fwd.misalignment_rad(0) * nav::kRadToDeg,
                     n.fwd.misalignment_rad(1) * nav::kRadToDeg, n.fwd.misalignment_rad(2) * nav::kRadToDeg, n.fwd.scale_factor,
                     sf(kDvlMis) * nav::kRadToDeg, sf(kDvlMis + 1) * nav::kRadToDeg, sf(kDvlMis + 2) * nav::kRadToDeg, sf(kDvlScale));
  }
  return close_check(f, path);
}

std::string write_trajectory_geojson(const std::string& path, const std::vector<SmoothedNode>& nodes,
                                     std::size_t max_points) {
  // RFC 7946: positions are [longitude, latitude, height] in WGS 84 degrees.
  nlohmann::json line = nlohmann::json::array();
  nlohmann::json features = nlohmann::json::array();
  for (const SmoothedNode& n : nodes) {
    const WholeState w = apply_error(n.fwd, n.dx);
    line.push_back({w.position.lon_rad * nav::kRadToDeg, w.position.lat_rad * nav::kRadToDeg, w.position.h_m});
  }
  features.push_back({{"type", "Feature"},
                      {"geometry", {{"type", "LineString"}, {"coordinates", line}}},
                      {"properties", {{"name", "smoothed track"}, {"nodes", nodes.size()}}}});
  const std::size_t step = nodes.size() > max_points && max_points > 0 ? (nodes.size() + max_points - 1) / max_points : 1;
  for (std::size_t i = 0; i < nodes.size(); i += step) {
    const SmoothedNode& n = nodes[i];
    nlohmann::json props = {{"t_s", static_cast<double>(n.fwd.t_ns) * 1e-9},
                            {"sigma_n_m", n.sigma(kPos)},
                            {"sigma_e_m", n.sigma(kPos + 1)},
                            {"sigma_d_m", n.sigma(kPos + 2)},
                            {"fwd_sigma_n_m", n.sigma_fwd(kPos)},
                            {"fwd_sigma_e_m", n.sigma_fwd(kPos + 1)},
                            {"fwd_sigma_d_m", n.sigma_fwd(kPos + 2)}};
    if (n.fwd.utc_unix_ns != kUnknownUtc) props["utc_unix_s"] = static_cast<double>(n.fwd.utc_unix_ns) * 1e-9;
    features.push_back({{"type", "Feature"}, {"geometry", {{"type", "Point"}, {"coordinates", line[i]}}}, {"properties", props}});
  }
  std::ofstream f(path, std::ios::trunc);
  if (!f) return path + ": cannot write";
  f << nlohmann::json{{"type", "FeatureCollection"}, {"features", features}}.dump() << "\n";
  return close_check(f, path);
}

std::string write_trajectory_kml(const std::string& path, const std::vector<SmoothedNode>& nodes) {
  // OGC KML 2.2: coordinates are "lon,lat,alt" tuples separated by white space.
  std::ofstream f(path, std::ios::trunc);
  if (!f) return path + ": cannot write";
  f << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n<Document>\n"
       "<name>navpost smoothed track</name>\n<Placemark>\n<name>smoothed track</name>\n<LineString>\n"
       "<altitudeMode>absolute</altitudeMode>\n<coordinates>\n";
  for (const SmoothedNode& n : nodes) {
    const WholeState w = apply_error(n.fwd, n.dx);
    f << fmt::format("{:.9f},{:.9f},{:.3f}\n", w.position.lon_rad * nav::kRadToDeg, w.position.lat_rad * nav::kRadToDeg, w.position.h_m);
  }
  f << "</coordinates>\n</LineString>\n</Placemark>\n</Document>\n</kml>\n";
  return close_check(f, path);
}

std::string write_calibration_toml(const std::string& path, const CalibrationOut& s, const CalibrationOut& fw,
                                   const std::string& comment) {
  std::ofstream f(path, std::ios::trunc);
  if (!f) return path + ": cannot write";
  auto vec = [](const double* v) { return fmt::format("[{:.6f}, {:.6f}, {:.6f}]", v[0], v[1], v[2]); };
  f << "# DVL calibration from navpost smooth (navctl calibration set --from FILE takes it).\n";
  if (!comment.empty()) f << "# " << comment << "\n";
  f << "misalignment_deg = " << vec(s.misalignment_deg) << "\n"
    << fmt::format("scale_factor = {:.8f}\n", s.scale_factor)
    << "sigma_misalignment_deg = " << vec(s.sigma_misalignment_deg) << "\n"
    << fmt::format("sigma_scale_factor = {:.8f}\n", s.sigma_scale_factor)
    << "forward_misalignment_deg = " << vec(fw.misalignment_deg) << "\n"
    << fmt::format("forward_scale_factor = {:.8f}\n", fw.scale_factor)
    << "forward_sigma_misalignment_deg = " << vec(fw.sigma_misalignment_deg) << "\n"
    << fmt::format("forward_sigma_scale_factor = {:.8f}\n", fw.sigma_scale_factor);
  return close_check(f, path);
}

}  // namespace post
