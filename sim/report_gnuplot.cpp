// SPDX-License-Identifier: Apache-2.0
#include "sim/report_gnuplot.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "sim/report_csv.hpp"

namespace sim {

namespace {

std::string col(const std::string& name) { return "$" + std::to_string(runs_csv_column_number(name)); }

/// One point per run of each trajectory: x = run index, y = expression.
std::string per_trajectory_plot(const MonteCarloDescription& d, const std::string& y) {
  const std::string traj_col = std::to_string(runs_csv_column_number("trajectory"));
  const std::string run_col = std::to_string(runs_csv_column_number("run"));
  std::string s = "plot ";
  for (std::size_t i = 0; i < d.trajectories.size(); ++i) {
    const std::string& t = d.trajectories[i];
    s += (i ? ", " : "") + std::string("'runs.csv' using ") + run_col + ":(strcol(" + traj_col + ") eq '" + t +
         "' ? " + y + " : 1/0) with points pt 7 ps 0.6 title '" + t + "'";
  }
  return s + "\n";
}

/// Single-quoted for the shell.
std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

std::string montecarlo_gnuplot_script(const MonteCarloDescription& d) {
  std::string gp = "set datafile separator ','\nset terminal pngcairo size 900,500\nset grid\nset key outside\n";
  for (const char* name : {"alpha", "beta", "gamma", "scale_factor"}) {
    const std::string n = name;
    const bool angle = n != "scale_factor";
    const std::string suffix = angle ? "_deg" : "";
    gp += "set output '" + n + "_error.png'\n";
    gp += "set title '" + n + " estimation error per run (set " + std::to_string(d.set) + ")'\nset xlabel 'run'\n";
    gp += std::string("set ylabel '") + (angle ? "error [deg]" : "error [-]") + "'\n";
    gp += per_trajectory_plot(d, col(n + "_est" + suffix) + "-" + col(n + "_true" + suffix));
  }
  gp += "set output 'misalignment_error_norm.png'\nset title 'misalignment error norm per run'\nset ylabel 'deg'\n";
  gp += per_trajectory_plot(d, col("misalignment_error_norm_deg"));
  return gp;
}

bool write_montecarlo_plots(const std::string& dir, const MonteCarloDescription& d) {
  {
    std::ofstream gp(dir + "/plots.gp");
    gp << montecarlo_gnuplot_script(d);
  }
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) return false;
  const std::string q = shell_quote(dir);
  if (std::system(("cd " + q + " && gnuplot plots.gp 2> plots.log").c_str()) != 0) {
    std::fprintf(stderr, "navsim montecarlo: gnuplot failed, see %s/plots.log\n", dir.c_str());
    return false;
  }
  return true;
}

}  // namespace sim
