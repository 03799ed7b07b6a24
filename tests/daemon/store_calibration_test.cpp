// SPDX-License-Identifier: Apache-2.0
// The calibration store: round trip (degrees in the file, radians inside), history bound, the
// accept -> entry mapping, and every kind of bad file loading as nothing with a reason.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <limits>

#include "daemon/record/calibration_store.hpp"
#include "daemon/record/calibration_toml.hpp"
#include "tests/daemon/record_test_util.hpp"

namespace navd::record {
namespace {

using test::TempDir;
constexpr double kDeg = nav::kDegToRad;

CalibrationEntry sample_entry(int i, bool utc_window) {
  CalibrationEntry e;
  e.calibration.misalignment_rad = nav::Vec3(0.1 * kDeg, -0.25 * kDeg, (1.5 + 0.01 * i) * kDeg);
  e.calibration.scale_factor = -0.0123 + 1e-5 * i;
  e.calibration.sigma_misalignment_rad = nav::Vec3(0.3 * kDeg, 0.04 * kDeg, 0.02 * kDeg);
  e.calibration.sigma_scale_factor = 4e-4;
  e.accepted_utc_ns = std::int64_t{1714564800} * 1'000'000'000 + 123'000'000 + i;
  e.accepted_parameters = {i % 2 == 0, true, true, true};
  e.navd_version = "0.1.0";
  e.window = utc_window ? DataWindow{true, std::int64_t{1714563000} * 1'000'000'000, std::int64_t{1714564700} * 1'000'000'000 + 5}
                        : DataWindow{false, 1'234'567'890'123, 2'234'567'890'000};
  e.manoeuvre = ManoeuvreSummary{2400.5, 1700.0, 2.1, 380.0 * kDeg, 372.0 * kDeg, 4};
  return e;
}

void expect_near(const CalibrationEntry& a, const CalibrationEntry& b) {
  // The file holds degrees with 17 significant digits: the round trip through * 180/pi and back
  // loses a few ulps at most.
  constexpr double tol = 1e-15;
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(a.calibration.misalignment_rad[k], b.calibration.misalignment_rad[k], tol);
    EXPECT_NEAR(a.calibration.sigma_misalignment_rad[k], b.calibration.sigma_misalignment_rad[k], tol);
  }
  EXPECT_EQ(a.calibration.scale_factor, b.calibration.scale_factor);
  EXPECT_EQ(a.calibration.sigma_scale_factor, b.calibration.sigma_scale_factor);
  EXPECT_EQ(a.accepted_utc_ns, b.accepted_utc_ns);
  EXPECT_EQ(a.accepted_parameters, b.accepted_parameters);
  EXPECT_EQ(a.source, b.source);
  EXPECT_EQ(a.navd_version, b.navd_version);
  ASSERT_EQ(a.window.has_value(), b.window.has_value());
  if (a.window) {
    EXPECT_EQ(a.window->utc, b.window->utc);
    // Monotonic windows are stored as seconds (double): about 1 us resolution at 1e3 s.
    const std::int64_t tol_ns = a.window->utc ? 0 : 1000;
    EXPECT_LE(std::llabs(a.window->start_ns - b.window->start_ns), tol_ns);
    EXPECT_LE(std::llabs(a.window->end_ns - b.window->end_ns), tol_ns);
  }
  ASSERT_EQ(a.manoeuvre.has_value(), b.manoeuvre.has_value());
  if (a.manoeuvre) {
    EXPECT_EQ(a.manoeuvre->distance_m, b.manoeuvre->distance_m);
    EXPECT_EQ(a.manoeuvre->duration_s, b.manoeuvre->duration_s);
    EXPECT_EQ(a.manoeuvre->loops, b.manoeuvre->loops);
    EXPECT_NEAR(a.manoeuvre->port_turned_rad, b.manoeuvre->port_turned_rad, 1e-12);
    EXPECT_NEAR(a.manoeuvre->starboard_turned_rad, b.manoeuvre->starboard_turned_rad, 1e-12);
    EXPECT_EQ(a.manoeuvre->straight_legs, b.manoeuvre->straight_legs);
  }
}

StoredCalibration sample_store(int entries) {
  StoredCalibration s;
  for (int i = 0; i < entries; ++i) push_current(s, sample_entry(i, i % 2 == 0));
  return s;
}

TEST(Store, RoundTrip) {
  TempDir dir;
  const std::string path = CalibrationStore::path_in(dir.str());
  StoredCalibration s = sample_store(5);
  CalibrationEntry set_by_hand;
  set_by_hand.source = "set";
  set_by_hand.calibration.misalignment_rad = nav::Vec3(0, 0, -2.0 * kDeg);
  set_by_hand.navd_version = "0.1.0";
  push_current(s, set_by_hand);  // no UTC, no window, no manoeuvre
  const CalibrationStore store;
  const SaveResult saved = store.save(path, s);
  ASSERT_TRUE(saved.ok) << saved.message;
  const LoadResult r = store.load(path);
  ASSERT_TRUE(r.stored.has_value()) << r.message;
  expect_near(r.stored->current, s.current);
  ASSERT_EQ(r.stored->history.size(), s.history.size());
  for (std::size_t i = 0; i < s.history.size(); ++i) expect_near(r.stored->history[i], s.history[i]);
}

TEST(Store, FileIsHumanReadableInDegrees) {
  const std::string text = to_toml(sample_store(2));
  EXPECT_NE(text.find("format = 'navd.calibration.v1'"), std::string::npos) << text;
  EXPECT_NE(text.find("[current]"), std::string::npos) << text;
  EXPECT_NE(text.find("[[history]]"), std::string::npos) << text;
  EXPECT_NE(text.find("accepted_utc = 2024-05-01T12:00:00.123"), std::string::npos) << text;
  EXPECT_NE(text.find("misalignment_deg = [ 0.10000000000000001, -0.25, 1.51 ]"), std::string::npos) << text;
  EXPECT_NE(text.find("start_utc = 2024-05-01T11:30:00Z"), std::string::npos) << text;
  EXPECT_NE(text.find("port_turned_deg = 380"), std::string::npos) << text;
}

TEST(Store, HistoryIsBounded) {
  TempDir dir;
  const std::string path = CalibrationStore::path_in(dir.str());
  StoredCalibration s;
  for (int i = 0; i < 150; ++i) push_current(s, sample_entry(i, true), 100);
  ASSERT_EQ(s.history.size(), 100u);
  EXPECT_EQ(s.history.front().accepted_utc_ns, sample_entry(50, true).accepted_utc_ns);
  // save trims too, keeping the newest.
  const CalibrationStore small({}, 10);
  ASSERT_TRUE(small.save(path, s).ok);
  const LoadResult r = small.load(path);
  ASSERT_TRUE(r.stored) << r.message;
  ASSERT_EQ(r.stored->history.size(), 10u);
  EXPECT_EQ(r.stored->history.front().accepted_utc_ns, sample_entry(140, true).accepted_utc_ns);
  EXPECT_EQ(r.stored->history.back().accepted_utc_ns, s.current.accepted_utc_ns);
}

TEST(Store, EntryFromAccept) {
  nav::AcceptResult a;
  a.ok = true;
  a.new_calibration.misalignment_rad = nav::Vec3(0.01, 0.02, 0.03);
  a.new_calibration.scale_factor = 0.004;
  a.accepted = {false, true, true, true};
  a.data_start = nav::Time{100'000'000'000};
  a.data_end = nav::Time{1'900'000'000'000};
  a.manoeuvre.distance_m = 2400;
  a.manoeuvre.collecting_s = 1750;
  a.manoeuvre.loops = 2;
  a.manoeuvre.port_turned_rad = 6.5;
  a.manoeuvre.starboard_turned_rad = 6.4;
  a.manoeuvre.straight_legs = 3;
  const std::int64_t offset = std::int64_t{1714560000} * 1'000'000'000;
  const CalibrationEntry utc = entry_from_accept(a, {std::int64_t{1714565000} * 1'000'000'000, offset, "0.1.0"});
  EXPECT_EQ(utc.calibration.scale_factor, 0.004);
  EXPECT_EQ(utc.accepted_parameters, a.accepted);
  ASSERT_TRUE(utc.window);
  EXPECT_TRUE(utc.window->utc);
  EXPECT_EQ(utc.window->start_ns, 100'000'000'000 + offset);
  EXPECT_EQ(utc.manoeuvre->duration_s, 1750);
  EXPECT_EQ(utc.manoeuvre->straight_legs, 3);
  const CalibrationEntry mono = entry_from_accept(a, {std::nullopt, std::nullopt, "0.1.0"});
  EXPECT_FALSE(mono.window->utc);
  EXPECT_EQ(mono.window->end_ns, 1'900'000'000'000);
  EXPECT_FALSE(mono.accepted_utc_ns);
}

TEST(Store, MissingFileStartsUncalibrated) {
  TempDir dir;
  const LoadResult r = load_calibration((dir.path() / "calibration.toml").string());
  EXPECT_FALSE(r.stored);
  EXPECT_NE(r.message.find("no stored calibration"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("starting uncalibrated"), std::string::npos) << r.message;
}

/// Sets `key` (a line "key = ...") in the first table `section` of a saved file to `value`
/// (the whole line when `value` is empty: deleted) and loads it.
LoadResult load_edited(const std::string& section, const std::string& key, const std::string& value) {
  std::string text = to_toml(sample_store(3));
  const auto sec = text.find(section);
  EXPECT_NE(sec, std::string::npos) << section;
  const auto at = text.find("\n" + key + " = ", sec);
  const auto indented = text.find(" " + key + " = ", sec);
  const auto pos = std::min(at, indented);
  EXPECT_NE(pos, std::string::npos) << key;
  if (sec == std::string::npos || pos == std::string::npos) return {};
  const auto eol = text.find('\n', pos + 1);
  text.replace(pos + 1, eol - pos - 1, value.empty() ? "" : key + " = " + value);
  return from_toml(text, "calibration.toml");
}
LoadResult load_edited(const std::string& key, const std::string& value) {
  return load_edited("[current]", key, value);
}

void expect_rejected(const LoadResult& r, const std::string& words) {
  EXPECT_FALSE(r.stored.has_value()) << "accepted; expected: " << words;
  EXPECT_NE(r.message.find(words), std::string::npos) << r.message;
}

TEST(Store, CorruptFilesLoadAsNothingWithAReason) {
  expect_rejected(from_toml("\x01\x02garbage = = [", "calibration.toml"), "not valid TOML");
  expect_rejected(from_toml("", "calibration.toml"), "format: missing");
  expect_rejected(load_edited("# navd:", "format", "\"other\""), "unsupported");
  expect_rejected(load_edited("scale_factor", "nan"), "current.scale_factor: not a finite number");
  expect_rejected(load_edited("scale_factor", "-inf"), "not a finite number");
  expect_rejected(load_edited("scale_factor", "3.5"), "current.scale_factor: out of range");
  expect_rejected(load_edited("scale_factor", "\"x\""), "expected a number");
  expect_rejected(load_edited("scale_factor", ""), "current.scale_factor: missing");
  expect_rejected(load_edited("misalignment_deg", "[ 400.0, 0, 0 ]"), "current.misalignment_deg: out of range");
  expect_rejected(load_edited("misalignment_deg", "[ 0, nan, 0 ]"), "not a finite number");
  expect_rejected(load_edited("misalignment_deg", "[ 1, 0.1 ]"), "expected 3 numbers");
  expect_rejected(load_edited("misalignment_deg", "[ 1, true, 0.1 ]"), "expected 3 numbers");
  expect_rejected(load_edited("sigma_misalignment_deg", "[ -0.3, 0.1, 0.1 ]"), "out of range");
  expect_rejected(load_edited("sigma_scale_factor", "-1"), "current.sigma_scale_factor: out of range");
  expect_rejected(load_edited("accepted_utc", "2024-05-01T12:00:00"), "needs a UTC offset");
  expect_rejected(load_edited("accepted_utc", "\"yesterday\""), "expected a date-time");
  expect_rejected(load_edited("[current.accepted_parameters]", "alpha", "1"),
                  "current.accepted_parameters.alpha: expected true or false");
  expect_rejected(load_edited("[current.accepted_parameters]", "k", ""), "current.accepted_parameters.k: missing");
  expect_rejected(load_edited("source", "\"guess\""), "current.source");
  expect_rejected(load_edited("[current.manoeuvre]", "loops", "-2"), "current.manoeuvre.loops: out of range");
  expect_rejected(load_edited("[current.window]", "end_utc", "2000-01-01T00:00:00Z"), "ends before it starts");
  expect_rejected(load_edited("[end]", "history_entries", "2"), "cut short");
  expect_rejected(load_edited("[[history]]", "scale_factor", "1e300"), "history[0].scale_factor: out of range");
  // The message names the line.
  expect_rejected(load_edited("scale_factor", "nan"), "(line ");
  // The unedited text loads (the edits above are what is rejected).
  EXPECT_TRUE(from_toml(to_toml(sample_store(3)), "calibration.toml").stored);
}

TEST(Store, EveryTruncationIsDetected) {
  const std::string text = to_toml(sample_store(3));
  ASSERT_TRUE(from_toml(text, "calibration.toml").stored);
  std::size_t end = text.size();
  while (end > 0 && std::isspace(static_cast<unsigned char>(text[end - 1]))) --end;
  for (std::size_t n = 0; n < end; ++n) {
    const LoadResult r = from_toml(text.substr(0, n), "calibration.toml");
    ASSERT_FALSE(r.stored.has_value()) << "a file cut at byte " << n << " of " << text.size() << " loaded";
  }
}

TEST(Store, GarbageFilesOnDisk) {
  TempDir dir;
  const std::string path = CalibrationStore::path_in(dir.str());
  test::write_bytes(path, {0xFF, 0x00, 0x13, '[', '[', 0x80});
  EXPECT_FALSE(load_calibration(path).stored);
  test::write_bytes(path, {});
  EXPECT_FALSE(load_calibration(path).stored);
  std::filesystem::remove(path);
  std::filesystem::create_directory(path);
  const LoadResult r = load_calibration(path);
  EXPECT_FALSE(r.stored);
  EXPECT_NE(r.message.find("not a regular file"), std::string::npos) << r.message;
}

/// The pid of a process that has exited (reaped: nobody holds it now).
pid_t gone_pid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  int st = 0;
  ::waitpid(pid, &st, 0);
  return pid;
}

TEST(Store, SaveCleansOnlyItsOwnStaleTempFiles) {
  TempDir dir;
  const std::string path = CalibrationStore::path_in(dir.str());
  ASSERT_TRUE(save_calibration(path, sample_store(2)).ok);
  // Left behind by a killed save: ours (the name a save makes) and its process is gone.
  const std::string stale = path + ".tmp-" + std::to_string(gone_pid());
  test::write_bytes(stale, {'x', '='});
  // Not ours to remove: a save in progress in a live process, and files that only share the prefix.
  const std::string live = path + ".tmp-" + std::to_string(::getppid());
  const std::string user_copy = path + ".tmp-backup", odd = path + ".tmp-12ab";
  for (const std::string& f : {live, user_copy, odd}) test::write_bytes(f, {'k', '='});
  test::write_bytes(dir.path() / "unrelated.toml", {'a'});
  ASSERT_TRUE(load_calibration(path).stored);  // temp files are never read
  ASSERT_TRUE(save_calibration(path, sample_store(3)).ok);
  EXPECT_FALSE(std::filesystem::exists(stale));
  for (const std::string& f : {live, user_copy, odd}) EXPECT_TRUE(std::filesystem::exists(f)) << f;
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "unrelated.toml"));
  EXPECT_EQ(load_calibration(path).stored->history.size(), 3u);
}

TEST(Store, AReadErrorIsDetectedNotTakenForAnEmptyFile) {
  // A regular file that cannot be read: /proc/self/clear_refs is write-only; root opens it
  // (no permission check) and read() then fails (EINVAL). Without root the open fails.
  const std::string path = "/proc/self/clear_refs";
  if (!std::filesystem::is_regular_file(path)) GTEST_SKIP() << path << " is not a regular file here";
  const LoadResult r = load_calibration(path);
  EXPECT_FALSE(r.stored);
  EXPECT_NE(r.message.find(::geteuid() == 0 ? "cannot read" : "cannot open"), std::string::npos) << r.message;
}

TEST(Store, SaveErrorsAreReturnedNotThrown) {
  TempDir dir;
  test::write_bytes(dir.path() / "file", {1});
  const SaveResult s = save_calibration((dir.path() / "file" / "calibration.toml").string(), sample_store(1));
  EXPECT_FALSE(s.ok);
  EXPECT_FALSE(s.message.empty());
  // A missing state directory is created.
  const std::string nested = CalibrationStore::path_in((dir.path() / "a" / "b").string());
  EXPECT_TRUE(save_calibration(nested, sample_store(1)).ok);
  EXPECT_TRUE(load_calibration(nested).stored);
}

}  // namespace
}  // namespace navd::record
