// SPDX-License-Identifier: Apache-2.0
// What a calibration command that changes the stored calibration leaves behind: the new entry in
// the store (an accepted calibration, or one set by hand), the store saved on the saver's thread
// (its fsyncs never on the I/O thread), and the reply told whether it was saved. The store's
// state is what status reports under "store".
#pragma once
#include <cstdint>
#include <functional>
#include <optional>

#include <boost/asio/io_context.hpp>
#include <nlohmann/json.hpp>

#include "daemon/app/stored_calibration.hpp"
#include "daemon/app/time_base.hpp"
#include "daemon/control/control_handler.hpp"
#include "daemon/core/engine_command.hpp"
#include "daemon/record/calibration_saver.hpp"
#include "daemon/state/health.hpp"

namespace navd {

class CalibrationPersistence {
 public:
  using UtcNow = std::function<std::optional<std::int64_t>()>;

  CalibrationPersistence(boost::asio::io_context& io, const TimeBase& time, StartCalibration& start,
                         record::CalibrationSaver& saver, UtcNow utc_now)
      : io_(io), time_(time), start_(start), saver_(saver), utc_now_(std::move(utc_now)) {}

  /// The engine executed `req` (r.ok): the reply, after the store is saved when the command changed it.
  void reply(const protocol::Request& req, const EngineReply& r, ReplyCallback done);
  void fill(StoreHealth& h) const;

 private:
  void add_accepted(const EngineReply& r, nlohmann::json& result);
  void add_set(const EngineReply& r);
  /// Saves the store on the saver's thread, then (back on the I/O thread) says in `result` and
  /// in the store's message whether it was saved, and replies.
  void save_and_reply(const char* what, std::int64_t request_id, nlohmann::json result, ReplyCallback done);
  void on_saved(const char* what, const record::SaveResult& s, nlohmann::json& result);

  boost::asio::io_context& io_;
  const TimeBase& time_;
  StartCalibration& start_;
  record::CalibrationSaver& saver_;
  UtcNow utc_now_;
};

}  // namespace navd
