// SPDX-License-Identifier: Apache-2.0
#include "daemon/app/calibration_persistence.hpp"

#include <boost/asio/post.hpp>

#include "daemon/app/version.hpp"
#include "daemon/control/status_builder.hpp"
#include "daemon/control/store_entries.hpp"
#include "daemon/log/log.hpp"
#include "protocol/status_json.hpp"

namespace navd {

void CalibrationPersistence::reply(const protocol::Request& req, const EngineReply& r, ReplyCallback done) {
  nlohmann::json result = nlohmann::json::object();
  const char* saved_as = nullptr;
  if (r.has_accept) {
    add_accepted(r, result);
    saved_as = "accepted";
  }
  if (req.cmd == protocol::Command::calibration_set_stored) {
    add_set(r);
    saved_as = "set";
  }
  result["stored"] = protocol::to_json(calibration_values(r.stored));
  if (saved_as) {
    save_and_reply(saved_as, req.id, std::move(result), std::move(done));
    return;
  }
  done(protocol::ok_reply(req.id, result));
}

void CalibrationPersistence::add_accepted(const EngineReply& r, nlohmann::json& result) {
  record::AcceptContext ctx;
  ctx.accepted_utc_ns = utc_now_();
  if (const auto u = utc_now_()) ctx.utc_minus_monotonic_ns = *u - time_.now();
  ctx.navd_version = kNavdVersion;
  record::push_current(start_.stored, record::entry_from_accept(r.accept, ctx));
  result["old"] = protocol::to_json(calibration_values(r.accept.old_calibration));
  result["new"] = protocol::to_json(calibration_values(r.accept.new_calibration));
  nlohmann::json taken = nlohmann::json::array();
  static const char* kNames[4] = {"alpha", "beta", "gamma", "k"};
  for (int i = 0; i < 4; ++i)
    if (r.accept.accepted[static_cast<std::size_t>(i)]) taken.push_back(kNames[i]);
  result["accepted"] = taken;
}

void CalibrationPersistence::add_set(const EngineReply& r) {
  record::CalibrationEntry e;
  e.calibration = r.stored;
  e.accepted_utc_ns = utc_now_();
  e.source = "set";
  e.navd_version = kNavdVersion;
  record::push_current(start_.stored, e);
}

void CalibrationPersistence::save_and_reply(const char* what, std::int64_t request_id, nlohmann::json result,
                                            ReplyCallback done) {
  saver_.save(start_.path, start_.stored,
              [this, what, request_id, result = std::move(result), done = std::move(done)](const record::SaveResult& s) {
                boost::asio::post(io_, [this, what, request_id, s, result, done]() mutable {
                  on_saved(what, s, result);
                  done(protocol::ok_reply(request_id, result));
                });
              });
}

void CalibrationPersistence::on_saved(const char* what, const record::SaveResult& s, nlohmann::json& result) {
  result["saved"] = s.ok;
  if (!s.ok) {
    result["save_error"] = s.message;
    start_.message = std::string("calibration ") + what + " but NOT saved to " + start_.path + ": " + s.message;
    log::error("{}", start_.message);
    return;
  }
  start_.loaded = true;
  start_.message = std::string("calibration ") + what + " and saved to " + start_.path;
  log::info("{}", start_.message);
}

void CalibrationPersistence::fill(StoreHealth& h) const {
  h.loaded = start_.loaded;
  h.message = start_.message;
  h.accepted_unix_s = start_.stored.current.accepted_utc_ns.value_or(0) / 1'000'000'000LL;
  h.history = start_.stored.history.size();
  h.entries = store_entries(start_.stored);
}

}  // namespace navd
