// SPDX-License-Identifier: Apache-2.0
// Calibration saves run on the saver's thread: a save stuck in fsync does not hold the caller,
// saves complete in the order asked, and none is abandoned at exit.
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <vector>

#include <gtest/gtest.h>

#include "daemon/record/calibration_saver.hpp"
#include "record_test_util.hpp"

namespace navd::record {
namespace {

StoredCalibration with_scale(double k) {
  StoredCalibration s;
  s.current.calibration.scale_factor = k;
  s.history.push_back(s.current);
  return s;
}

TEST(CalibrationSaver, StuckSaveDoesNotHoldTheCallerAndTheLastAskedIsTheFile) {
  test::TempDir dir;
  const std::string path = CalibrationStore::path_in(dir.str());
  std::mutex m;
  std::condition_variable cv;
  bool gate_open = false, stuck = false, timed_out = false;
  std::vector<double> done_order;
  {
    CalibrationSaver saver([&](const std::string& p, const StoredCalibration& s) {
      {
        std::unique_lock lock(m);
        stuck = true;
        cv.notify_all();
        // The stand-in for an fsync that takes as long as the disk wants.
        if (!cv.wait_for(lock, std::chrono::seconds(30), [&] { return gate_open; })) timed_out = true;
      }
      return save_calibration(p, s);
    });
    for (double k : {0.01, 0.02, 0.03})
      saver.save(path, with_scale(k), [&, k](const SaveResult& r) {
        std::lock_guard lock(m);
        EXPECT_TRUE(r.ok) << r.message;
        done_order.push_back(k);
      });
    {
      std::unique_lock lock(m);
      ASSERT_TRUE(cv.wait_for(lock, std::chrono::seconds(30), [&] { return stuck; }));
      // Three saves asked and the caller is here, with the first still stuck in the disk.
      EXPECT_FALSE(timed_out);
      EXPECT_TRUE(done_order.empty());
      gate_open = true;
    }
    cv.notify_all();
  }  // the destructor finishes all three
  EXPECT_FALSE(timed_out);
  EXPECT_EQ(done_order, (std::vector<double>{0.01, 0.02, 0.03}));
  const LoadResult loaded = load_calibration(path);
  ASSERT_TRUE(loaded.stored) << loaded.message;
  EXPECT_DOUBLE_EQ(loaded.stored->current.calibration.scale_factor, 0.03);
}

TEST(CalibrationSaver, AFailedSaveIsReportedToTheCallback) {
  test::TempDir dir;
  record::test::write_bytes(dir.path() / "file", {1});
  std::mutex m;
  std::condition_variable cv;
  std::optional<SaveResult> got;
  CalibrationSaver saver;
  saver.save((dir.path() / "file" / "calibration.toml").string(), with_scale(0.01), [&](const SaveResult& r) {
    std::lock_guard lock(m);
    got = r;
    cv.notify_all();
  });
  std::unique_lock lock(m);
  ASSERT_TRUE(cv.wait_for(lock, std::chrono::seconds(30), [&] { return got.has_value(); }));
  EXPECT_FALSE(got->ok);
  EXPECT_FALSE(got->message.empty());
}

}  // namespace
}  // namespace navd::record
