// SPDX-License-Identifier: Apache-2.0
#include "tui/client/replay_source.hpp"

#include <algorithm>
#include <cmath>

#include "protocol/json_reader.hpp"
#include "protocol/reply.hpp"
#include "protocol/status_json.hpp"

namespace navd::tui {

protocol::Result<ReplaySource> ReplaySource::open(const std::string& path, double speed, Clock::time_point now) {
  using R = protocol::Result<ReplaySource>;
  if (!std::isfinite(speed) || speed <= 0.0 || speed > 1e6)
    return R::failure("--speed must be a number above 0 and at most 1e6, got " + std::to_string(speed));
  ReplaySource r;
  r.path_ = path;
  r.speed_ = speed;
  r.file_.open(path);
  if (!r.file_) return R::failure("cannot open the telemetry file " + path);
  r.conn_.source = path;
  r.conn_.state = Connection::State::replay;
  r.conn_.read_only = true;
  r.conn_.read_only_reason = "replay of a recording: commands go nowhere";
  r.next_due_ = now;
  if (!r.load_next()) {
    const std::string why = r.first_error_.empty() ? "no telemetry lines" : "no readable telemetry line (first error: " + r.first_error_ + ")";
    return R::failure(path + ": " + why);
  }
  r.describe();
  return R::success(std::move(r));
}

bool ReplaySource::load_next() {
  std::string line;
  next_.reset();
  while (std::getline(file_, line)) {
    ++line_no_;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    protocol::Result<protocol::ServerMessage> m = protocol::parse_server_line(line);
    if (m && m->type == protocol::ServerMessage::Type::telemetry) {
      next_ = std::move(m->telemetry);
      return true;
    }
    std::string error;
    if (std::optional<nlohmann::json> j = protocol::parse_json(line, error); j && j->is_object() && !j->contains("type")) {
      protocol::Result<protocol::Status> s = protocol::parse_status(*j);
      if (s) {
        next_ = std::move(s).value();
        return true;
      }
      error = s.error();
    } else if (m) {
      error = "not a telemetry line";
    } else if (error.empty()) {
      error = m.error();
    }
    ++skipped_;
    if (first_error_.empty()) first_error_ = "line " + std::to_string(line_no_) + ": " + error;
  }
  ended_ = true;
  return false;
}

void ReplaySource::describe() {
  conn_.state = ended_ ? Connection::State::replay_ended : Connection::State::replay;
  std::string d = std::to_string(played_) + " records";
  if (speed_ != 1.0) d += ", x" + std::to_string(speed_).substr(0, std::to_string(speed_).find('.') + 2);
  if (paused_) d += ", PAUSED";
  if (skipped_) d += ", " + std::to_string(skipped_) + " bad lines skipped (" + first_error_ + ")";
  conn_.detail = d;
}

std::vector<protocol::Status> ReplaySource::due(Clock::time_point now) {
  std::vector<protocol::Status> out;
  while (!paused_ && next_ && now >= next_due_ && out.size() < kMaxPerCall) {
    const double t = next_->t_s;
    out.push_back(std::move(*next_));
    ++played_;
    if (!load_next()) break;
    double dt = std::isfinite(t) && std::isfinite(next_->t_s) ? next_->t_s - t : 0.0;
    dt = std::clamp(dt, 0.0, kMaxGap_s);
    next_due_ += std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(dt / speed_));
  }
  if (!out.empty() || ended_) describe();
  return out;
}

std::chrono::milliseconds ReplaySource::until_next(Clock::time_point now) const {
  if (paused_ || !next_) return std::chrono::milliseconds(1000);
  if (now >= next_due_) return std::chrono::milliseconds(0);
  return std::chrono::duration_cast<std::chrono::milliseconds>(next_due_ - now) + std::chrono::milliseconds(1);
}

void ReplaySource::toggle_pause(Clock::time_point now) {
  paused_ = !paused_;
  if (!paused_) next_due_ = now;  // resume from here, without a burst of the paused time
  describe();
}

std::optional<protocol::Status> ReplaySource::step() {
  if (!next_) return std::nullopt;
  protocol::Status s = std::move(*next_);
  ++played_;
  load_next();
  describe();
  return s;
}

}  // namespace navd::tui
