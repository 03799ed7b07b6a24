// SPDX-License-Identifier: Apache-2.0
// Test helper for the kill -9 test: saves versions N = 1, 2, 3, ... of the calibration to the
// file given as argv[1] as fast as it can, continuing from the version already in the file.
// Version N has scale_factor N * 1e-6, navd_version "writer-N" and history entries N-99..N.
// After the first save of its run it writes "saved\n" to stdout, so the test kills it while it
// is saving, not while it is starting. Exits 3 if the file it starts from does not load (the guarantee under test is broken),
// 2 on a save error; it stops by itself after 120 s so that it can never be left behind.
#include <sys/prctl.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>

#include "daemon/record/calibration_store.hpp"

int main(int argc, char** argv) {
  using namespace navd::record;
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s CALIBRATION_FILE\n", argv[0]);
    return 64;
  }
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // the test died: so do we
  const std::string path = argv[1];
  StoredCalibration stored;
  long n = 0;
  if (std::filesystem::exists(path)) {
    LoadResult r = load_calibration(path);
    if (!r.stored) {
      std::fprintf(stderr, "%s\n", r.message.c_str());
      return 3;
    }
    stored = std::move(*r.stored);
    n = std::lround(stored.current.calibration.scale_factor * 1e6);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  bool first = true;
  while (std::chrono::steady_clock::now() < deadline) {
    ++n;
    CalibrationEntry e;
    e.calibration.scale_factor = static_cast<double>(n) * 1e-6;
    e.calibration.misalignment_rad = nav::Vec3(0.001, -0.002, static_cast<double>(n % 1000) * 1e-5);
    e.accepted_utc_ns = std::int64_t{1714564800} * 1'000'000'000 + n;
    e.navd_version = "writer-" + std::to_string(n);
    push_current(stored, e, 100);
    const SaveResult s = save_calibration(path, stored, 100);
    if (!s.ok) {
      std::fprintf(stderr, "%s\n", s.message.c_str());
      return 2;
    }
    if (first) {
      std::fputs("saved\n", stdout);
      std::fflush(stdout);
      first = false;
    }
  }
  return 0;
}
