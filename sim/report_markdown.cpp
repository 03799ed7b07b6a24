// SPDX-License-Identifier: Apache-2.0
#include "sim/report_markdown.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace sim {

namespace {

// The paper's tables 3-6 (mean, std) for set 1 and set 2.
struct PaperRow {
  double norm_mean, norm_std, sf_mean, sf_std;
};
PaperRow paper(int set, const std::string& traj) {
  if (set == 1) {
    if (traj == "traj01") return {0.50, 0.28, 0.0066, 0.0044};
    if (traj == "traj02") return {0.39, 0.18, 0.0052, 0.0031};
    return {0.36, 0.22, 0.0046, 0.0032};
  }
  if (traj == "traj01") return {0.38, 0.14, 0.0064, 0.0046};
  if (traj == "traj02") return {0.37, 0.14, 0.0059, 0.0045};
  return {0.35, 0.15, 0.0058, 0.0042};
}

template <typename... Args>
std::string format(const char* fmt, Args... args) {
  char row[512];
  std::snprintf(row, sizeof row, fmt, args...);
  return row;
}

/// rms error / mean sigma: ~1 for a consistent filter.
double consistency(double rms, double sigma_mean) { return rms / std::max(sigma_mean, 1e-12); }

}  // namespace

std::string summary_markdown(const MonteCarloDescription& d, const std::vector<TrajectorySummary>& summaries) {
  std::string norm_table, sf_table, angle_table, conv_table;
  for (const TrajectorySummary& t : summaries) {
    const char* traj = t.trajectory.c_str();
    const PaperRow p = paper(d.set, t.trajectory);
    const Stats& sn = t.misalignment_error_norm_deg;
    const Stats& ss = t.scale_factor_error_abs;
    const Stats& se = t.scale_factor_error_signed;
    norm_table += format("| %s | %.3f | %.3f | %.2f | %.2f | %.3f |\n", traj, sn.mean, sn.std, p.norm_mean, p.norm_std,
                         t.misalignment_sigma_norm_mean_deg);
    sf_table += format("| %s | %.5f | %.5f | %.4f | %.4f | %.5f |\n", traj, ss.mean, ss.std, p.sf_mean, p.sf_std,
                       t.scale_factor_sigma_mean);
    for (int a = 0; a < 3; ++a) {
      const Stats& s = t.angle_error_deg[a];
      angle_table += format("| %s | %s | %.4f | %.4f | %.4f | %.4f | %.2f |\n", traj, kAngleNames[a], s.mean, s.std,
                            s.rms, t.angle_sigma_mean_deg[a], consistency(s.rms, t.angle_sigma_mean_deg[a]));
    }
    angle_table += format("| %s | scale factor | %.5f | %.5f | %.5f | %.5f | %.2f |\n", traj, se.mean, se.std, se.rms,
                          t.scale_factor_sigma_mean, consistency(se.rms, t.scale_factor_sigma_mean));
    const Stats& c = t.convergence_time_s;
    conv_table += format("| %s | %d / %d | %d | %.0f | %.0f | %.0f | %.0f |\n", traj, t.converged_runs, t.runs,
                         t.ever_converged_runs, c.mean, c.std, c.min, c.max);
  }
  const bool set1 = d.set == 1;
  std::string md = "# navsim Monte Carlo, test set " + std::to_string(d.set) + "\n\n";
  md += std::to_string(d.runs) + " runs per trajectory, master seed " + std::to_string(d.seed) + ", GNSS velocity " +
        (d.gnss_velocity ? "on" : "off") + ", GNSS " + (d.gnss_gauss_markov ? "Gauss-Markov" : "white") +
        ". Paper: tables " + (set1 ? "3-4" : "5-6") + ".\n\n";
  md += std::string("## Norm of the misalignment-angle error [deg] (paper table ") + (set1 ? "3" : "5") + ")\n\n" +
        "| trajectory | mean | std | paper mean | paper std | mean filter sigma (norm) |\n|---|---|---|---|---|---|\n" +
        norm_table;
  md += std::string("\n## Scale-factor error, absolute (paper table ") + (set1 ? "4" : "6") + ")\n\n" +
        "| trajectory | mean | std | paper mean | paper std | mean filter sigma |\n|---|---|---|---|---|---|\n" + sf_table;
  md += "\n## Per-parameter error and consistency (rms error / mean sigma should be ~1)\n\n"
        "| trajectory | parameter | mean | std | rms | mean sigma | rms / sigma |\n|---|---|---|---|---|---|---|\n" +
        angle_table;
  md += "\n## Convergence (calibration manager)\n\n"
        "| trajectory | converged at the end | ever converged | first convergence mean [s] | std [s] | min [s] | max [s] |\n"
        "|---|---|---|---|---|---|---|\n" +
        conv_table;
  return md;
}

void write_summary_markdown(const std::string& path, const MonteCarloDescription& d,
                            const std::vector<TrajectorySummary>& summaries) {
  std::ofstream f(path);
  f << summary_markdown(d, summaries);
  f.close();
  if (!f) throw std::runtime_error(path + ": cannot write");
}

}  // namespace sim
