// SPDX-License-Identifier: Apache-2.0
#include "sim/paper_reports.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "sim/report_run.hpp"

namespace sim {

nlohmann::json calibration_effect(const Scenario& base, const std::string& dir) {
  nlohmann::json out;
  RunOptions opt;
  opt.history_interval_s = 1.0;
  for (const CalibrationMode m : {CalibrationMode::Known, CalibrationMode::None}) {
    Scenario sc = base;
    sc.calibration = m;
    const RunResult r = run_simulation(sc, opt);
    nlohmann::json j = run_result_json(r);
    double v2 = 0;
    for (const RunSample& s : r.history) v2 += s.velocity_error_ned_mps.head<2>().squaredNorm();
    j["velocity_error_rms_mps"] = r.history.empty() ? 0.0 : std::sqrt(v2 / static_cast<double>(r.history.size()));
    out[to_string(m)] = j;
    if (!dir.empty()) write_run_plots(r, dir + "/" + to_string(m));
  }
  if (!dir.empty()) std::ofstream(dir + "/calibration_effect.json") << out.dump(2) << "\n";
  return out;
}

std::vector<OutageStats> outage_stats(const Scenario& sc, const RunResult& r) {
  std::vector<OutageStats> out;
  for (const auto& [start, duration] : sc.gnss.outages) {
    OutageStats o;
    o.start_s = start;
    o.duration_s = duration;
    std::vector<double> vnorm;
    const RunSample* prev = nullptr;
    for (const RunSample& s : r.history) {
      if (s.t_s < start || s.t_s > start + duration) continue;
      o.max_north_error_m = std::max(o.max_north_error_m, std::abs(s.position_error_ned_m.x()));
      o.max_east_error_m = std::max(o.max_east_error_m, std::abs(s.position_error_ned_m.y()));
      o.final_horizontal_error_m = s.position_error_ned_m.head<2>().norm();
      vnorm.push_back(s.velocity_error_ned_mps.norm());
      if (prev) o.distance_m += (s.truth_ned_m - prev->truth_ned_m).head<2>().norm();
      prev = &s;
    }
    double m = 0, v = 0;
    for (double x : vnorm) m += x;
    if (!vnorm.empty()) m /= static_cast<double>(vnorm.size());
    for (double x : vnorm) v += (x - m) * (x - m);
    o.velocity_error_norm_std_mps = vnorm.size() > 1 ? std::sqrt(v / static_cast<double>(vnorm.size() - 1)) : 0.0;
    o.error_percent_of_distance = o.distance_m > 0 ? 100.0 * o.final_horizontal_error_m / o.distance_m : 0.0;
    out.push_back(o);
  }
  return out;
}

nlohmann::json outage_report(const Scenario& base, const std::string& dir) {
  nlohmann::json out;
  RunOptions opt;
  opt.history_interval_s = 1.0;
  std::string md = "# GNSS outages with and without DVL calibration (paper tables 9-11)\n\n";
  md += "| run | outage | start [s] | length [s] | max N [m] | max E [m] | final [m] | distance [m] | % of DT | "
        "velocity-error std [m/s] |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const CalibrationMode m : {CalibrationMode::Estimate, CalibrationMode::None}) {
    Scenario sc = base;
    sc.calibration = m;
    const RunResult r = run_simulation(sc, opt);
    nlohmann::json j = run_result_json(r);
    nlohmann::json arr = nlohmann::json::array();
    int k = 1;
    for (const OutageStats& o : outage_stats(sc, r)) {
      arr.push_back({{"start_s", o.start_s},
                     {"duration_s", o.duration_s},
                     {"max_north_error_m", o.max_north_error_m},
                     {"max_east_error_m", o.max_east_error_m},
                     {"final_horizontal_error_m", o.final_horizontal_error_m},
                     {"distance_m", o.distance_m},
                     {"error_percent_of_distance", o.error_percent_of_distance},
                     {"velocity_error_norm_std_mps", o.velocity_error_norm_std_mps}});
      char row[512];
      std::snprintf(row, sizeof row, "| %s | S%d | %.0f | %.0f | %.1f | %.1f | %.1f | %.0f | %.3f %% | %.4f |\n",
                    m == CalibrationMode::Estimate ? "with calibration" : "without calibration", k++, o.start_s,
                    o.duration_s, o.max_north_error_m, o.max_east_error_m, o.final_horizontal_error_m, o.distance_m,
                    o.error_percent_of_distance, o.velocity_error_norm_std_mps);
      md += row;
    }
    j["outages"] = arr;
    out[m == CalibrationMode::Estimate ? "with_calibration" : "without_calibration"] = j;
    if (!dir.empty()) write_run_plots(r, dir + "/" + (m == CalibrationMode::Estimate ? "with" : "without"));
  }
  md += "\nPaper (sea trial): max N/E error S1 5/7 m with, 56/102 m without; S2 6/7 m with, 167/38 m without; "
        "error/DT 0.3 % and 0.2 % with, 3.8 % and 3.5 % without; velocity-error std 0.013 / 0.023 m/s with, "
        "0.132 / 0.089 m/s without.\n";
  if (!dir.empty()) {
    std::filesystem::create_directories(dir);
    std::ofstream(dir + "/outage.json") << out.dump(2) << "\n";
    std::ofstream(dir + "/outage.md") << md;
  }
  return out;
}

}  // namespace sim
