// SPDX-License-Identifier: Apache-2.0
#include "post/smooth_command.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <utility>

#include <fmt/format.h>

#include "daemon/app/replay.hpp"
#include "daemon/core/nav_engine.hpp"
#include "post/backward_pass.hpp"
#include "post/outputs.hpp"
#include "post/report.hpp"

namespace post {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// One progress line on stderr at most every second.
class Progress {
 public:
  Progress(bool on, const char* what) : on_(on), what_(what), t0_(Clock::now()), last_(t0_) {}
  void report(double fraction, double data_s) {
    if (!on_ || seconds_since(last_) < 1.0) return;
    last_ = Clock::now();
    const double wall = seconds_since(t0_);
    const double left = fraction > 0 ? wall * (1.0 - fraction) / fraction : 0.0;
    std::fprintf(stderr, "navpost: %s %5.1f %%, %.0fx real time, %.0f s left\n", what_, 100.0 * fraction,
                 wall > 0 ? data_s / wall : 0.0, left);
  }

 private:
  bool on_;
  const char* what_;
  Clock::time_point t0_, last_;
};

bool in_window(const SmoothedNode& n, const SmoothOptions& o) {
  if (!o.from_utc_s && !o.to_utc_s) return true;
  if (n.fwd.utc_unix_ns == kUnknownUtc) return false;
  const double utc = static_cast<double>(n.fwd.utc_unix_ns) * 1e-9;
  return (!o.from_utc_s || utc >= *o.from_utc_s) && (!o.to_utc_s || utc <= *o.to_utc_s);
}
}  // namespace

std::optional<double> parse_utc(const std::string& text) {
  if (text.empty()) return std::nullopt;
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size()) return v;
  } catch (const std::exception&) {
  }
  std::tm tm{};
  std::istringstream in(text);
  in >> std::get_time(&tm, "%Y-%m-%dT%H:%M:%S");
  if (in.fail()) return std::nullopt;
  double frac = 0.0;
  if (in.peek() == '.') {
    std::string digits;
    in.get();
    while (std::isdigit(in.peek())) digits += static_cast<char>(in.get());
    if (digits.empty()) return std::nullopt;
    frac = std::stod("0." + digits);
  }
  if (in.peek() == 'Z') in.get();
  if (in.peek() != std::char_traits<char>::eof()) return std::nullopt;
  return static_cast<double>(timegm(&tm)) + frac;
}

namespace {
bool make_out_dir(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    std::fprintf(stderr, "navpost: cannot create %s: %s\n", dir.c_str(), ec.message().c_str());
    return false;
  }
  return true;
}

struct ForwardRun {
  navd::ReplayFeedResult fed;
  double wall_s = 0.0;
  double recording_s = 0.0;  ///< from the first recorded chunk to the last
};

/// navd's replay with the smoother's recorder on the filter, the log finished; 0 or the exit status.
int run_forward(const SmoothOptions& opt, SmootherLogWriter& writer, const std::string& log_path, ForwardRun& out) {
  const auto wall0 = Clock::now();
  std::optional<std::int64_t> t_first, t_now;
  Progress progress(opt.progress, "forward ");
  navd::ReplayHooks hooks;
  hooks.engine_ready = [&](navd::NavEngine& engine, const navd::DaemonConfig&) { engine.set_filter_observer(&writer); };
  hooks.after_imu = [&](const navd::ImuInput& in, navd::NavEngine&) {
    writer.set_utc_offset_ns(in.utc_unix_ns ? std::optional<std::int64_t>(*in.utc_unix_ns - in.sample.t.ns) : std::nullopt);
  };
  hooks.before_record = [&](std::int64_t t) {
    if (!t_first) t_first = t;
    t_now = t;
  };
  hooks.progress = [&](std::uint64_t done, std::uint64_t total) {
    progress.report(total ? static_cast<double>(done) / static_cast<double>(total) : 1.0,
                    t_first ? static_cast<double>(*t_now - *t_first) * 1e-9 : 0.0);
  };
  out.fed = navd::replay_feed(opt.inputs, opt.config_path, hooks);
  if (out.fed.exit_code != 0) {
    std::error_code ec;
    std::filesystem::remove(log_path, ec);
    return out.fed.exit_code;
  }
  if (!writer.finish()) {
    std::fprintf(stderr, "navpost: %s\n", writer.error().c_str());
    return 1;
  }
  out.wall_s = seconds_since(wall0);
  out.recording_s = t_first ? static_cast<double>(*t_now - *t_first) * 1e-9 : 0.0;
  return 0;
}

std::vector<std::string> report_damage(const std::vector<navd::record::LogDamage>& damage) {
  std::vector<std::string> lines;
  for (const navd::record::LogDamage& d : damage) {
    lines.push_back(navd::record::describe(d));
    std::fprintf(stderr, "navpost: damaged recording, smoothed up to the damage: %s\n", lines.back().c_str());
  }
  return lines;
}

/// The backward pass over the log, its progress scaled to the recording's length.
BackwardResult run_backward(const SmoothOptions& opt, const std::string& log_path, double recording_s, double& wall_s) {
  const auto wall1 = Clock::now();
  Progress progress(opt.progress, "backward");
  BackwardResult back = smooth_backward(log_path, {}, [&](std::uint64_t done, std::uint64_t total) {
    const double f = total ? static_cast<double>(done) / static_cast<double>(total) : 1.0;
    progress.report(f, f * recording_s);
  });
  wall_s = seconds_since(wall1);
  return back;
}

std::vector<SmoothedNode> nodes_in_window(const std::vector<SmoothedNode>& all, const SmoothOptions& opt) {
  std::vector<SmoothedNode> nodes;
  for (const SmoothedNode& n : all)
    if (in_window(n, opt)) nodes.push_back(n);
  return nodes;
}

/// The smoothed calibration where it is best known (the first of equal sigmas).
const SmoothedNode& best_calibrated(const std::vector<SmoothedNode>& nodes) {
  const SmoothedNode* best = &nodes.front();
  for (const SmoothedNode& n : nodes)
    if (n.sigma(nav::sx::kDvlScale) < best->sigma(nav::sx::kDvlScale)) best = &n;
  return *best;
}

/// trajectory.csv/.geojson/.kml, calibration.toml, the plots and report.md; false after an error.
bool write_outputs(const std::string& dir, const std::vector<SmoothedNode>& nodes, const ReportFacts& facts) {
  for (const std::string& err :
       {write_trajectory_csv(dir + "/trajectory.csv", nodes), write_trajectory_geojson(dir + "/trajectory.geojson", nodes),
        write_trajectory_kml(dir + "/trajectory.kml", nodes),
        write_calibration_toml(dir + "/calibration.toml", facts.smoothed, facts.forward, facts.calibration_note)}) {
    if (!err.empty()) {
      std::fprintf(stderr, "navpost: %s\n", err.c_str());
      return false;
    }
  }
  std::string plot_note;
  const bool plotted = write_report_plots(dir, plot_note);
  if (!plotted) std::fprintf(stderr, "navpost: %s\n", plot_note.c_str());
  if (const std::string err = write_report(dir, nodes, facts, plot_note, plotted); !err.empty()) {
    std::fprintf(stderr, "navpost: %s\n", err.c_str());
    return false;
  }
  return true;
}

void print_summary(const std::string& dir, const std::vector<SmoothedNode>& nodes, const ReportFacts& facts) {
  double fwd_h = 0, sm_h = 0;
  for (const SmoothedNode& n : nodes) {
    fwd_h = std::max(fwd_h, std::hypot(n.sigma_fwd(0), n.sigma_fwd(1)));
    sm_h = std::max(sm_h, std::hypot(n.sigma(0), n.sigma(1)));
  }
  std::printf("navpost smooth: %.0f s recorded, %zu rows, max horizontal sigma %.2f m smoothed (forward %.2f m), "
              "k %.6f +- %.6f, %.0fx real time, %.1f MB backward log%s -> %s\n",
              facts.recording_s, nodes.size(), sm_h, fwd_h, facts.smoothed.scale_factor, facts.smoothed.sigma_scale_factor,
              facts.recording_s / std::max(1e-9, facts.forward_wall_s + facts.backward_wall_s),
              static_cast<double>(facts.log_bytes) / 1e6, facts.damage.empty() ? "" : ", DAMAGED (see report.md)",
              dir.c_str());
}
}  // namespace

int run_smooth(const SmoothOptions& opt) {
  if (!make_out_dir(opt.out_dir)) return 1;
  const std::string log_path = opt.out_dir + "/.navpost-backward.log";
  SmootherLogWriter writer(log_path, opt.node_interval_s);
  if (!writer.ok()) {
    std::fprintf(stderr, "navpost: %s\n", writer.error().c_str());
    return 1;
  }
  ForwardRun fwd;
  if (const int code = run_forward(opt, writer, log_path, fwd); code != 0) return code;
  std::vector<std::string> damage = report_damage(fwd.fed.damage);
  std::error_code ec;
  if (writer.nodes() < 2) {
    std::fprintf(stderr, "navpost: the filter never navigated in %s (%llu IMU samples): nothing to smooth\n",
                 opt.inputs.front().c_str(), static_cast<unsigned long long>(fwd.fed.imu_samples));
    std::filesystem::remove(log_path, ec);
    return 1;
  }

  double backward_wall_s = 0.0;
  const BackwardResult back = run_backward(opt, log_path, fwd.recording_s, backward_wall_s);
  const std::uint64_t log_bytes = writer.bytes_written();
  std::filesystem::remove(log_path, ec);
  if (!back.error.empty()) {
    std::fprintf(stderr, "navpost: backward pass: %s\n", back.error.c_str());
    return 1;
  }
  const std::vector<SmoothedNode> nodes = nodes_in_window(back.nodes, opt);
  if (nodes.empty()) {
    std::fprintf(stderr, "navpost: no smoothed sample inside --from/--to (UTC known: %s)\n",
                 back.nodes.back().fwd.utc_unix_ns == kUnknownUtc ? "no" : "yes");
    return 1;
  }

  // The smoothed calibration where it is best known; the forward one at the end of the filter.
  const SmoothedNode& best = best_calibrated(nodes);
  ReportFacts facts;
  facts.inputs = opt.inputs;
  facts.damage = std::move(damage);
  facts.recording_s = fwd.recording_s;
  facts.forward_wall_s = fwd.wall_s;
  facts.backward_wall_s = backward_wall_s;
  facts.log_bytes = log_bytes;
  facts.nodes = nodes.size();
  facts.smoothed = smoothed_calibration(best);
  facts.forward = forward_calibration(back.nodes.back());
  facts.calibration_note = fmt::format("Smoothed calibration taken at t = {:.1f} s, where its sigma is smallest.",
                                       static_cast<double>(best.fwd.t_ns) * 1e-9);
  if (!write_outputs(opt.out_dir, nodes, facts)) return 1;
  print_summary(opt.out_dir, nodes, facts);
  return 0;
}

}  // namespace post
