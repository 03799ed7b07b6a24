// SPDX-License-Identifier: Apache-2.0
// Turns the navigation snapshot into the NMEA 0183 sentences due now (protocols.md, "NMEA 0183
// output"; issue 7 section 5). Pure: no I/O, no clock of its own, no allocation per sentence
// once the batch's string has its capacity.
//
// Schedule: each configured sentence has its own rate; it is due when the solution's time
// crosses a whole multiple of its period (slot = floor(t / period)), so the same input gives
// the same output in replay and a 10 Hz GGA falls on .0 .1 .2 ... of the UTC second. The time
// is the solution's UTC when known, else the solution's own (monotonic) time; the first call on
// a time base only sets the slots (nothing is sent before the first boundary). A sentence goes
// at most once per compose() call: called slower than its rate, it goes at the call rate.
//
// Honest quality:
//   - before alignment (mode waiting/aligning, or the core not in AlignPhase::Navigating):
//     nothing but ZDA, and ZDA only when UTC is known;
//   - GGA quality 1 while GNSS is in use (mode navigating; DGPS/RTK 2/4/5 are receiver
//     qualities navd does not claim), 6 while dead reckoning or free inertial; RMC status A
//     with mode A or E (estimated) accordingly. (NMEA 0183 v2.3 notes are read by some to
//     require status V whenever the mode is not A/D; navd keeps A+E as issue 7 asks so that
//     consumers keep the estimated position and see it flagged E.)
//   - the position is invalid when not finite, or its horizontal sigma exceeds
//     max_horizontal_sigma_m, or the solution is older than kMaxSolutionAgeNs at now_ns (its
//     IMU sample arrived that late, a stalled reader): GGA quality 0 without position, RMC status V mode N, VTG
//     mode N without values;
//   - while UTC is unknown, no time-tagged sentence (GGA, RMC, ZDA, GST, PASHR) is sent;
//     HDT, VTG and PRDID carry no time and still go.
// Fields:
//   - GGA altitude: MSL altitude = ellipsoidal height - geoid separation, the separation the
//     GNSS receiver gave with its last fix (or the sensor's default_geoid_separation_m when it
//     gave none, and before any fix); navd has no geoid model of its own. altitude +
//     separation is always the ellipsoidal height navd estimates.
//     Satellites and HDOP are empty (not ours to claim).
//   - GST: RMS = horizontal sigma sqrt(sN^2 + sE^2); the filter publishes no N/E
//     correlation, so the ellipse axes are max/min(sN, sE) oriented 0 or 90 deg true.
//   - VTG/RMC course: empty below kMinCourseSpeedMps (the direction of a near-zero velocity is
//     noise); magnetic course and variation empty (no magnetic model).
//   - PASHR (conventions of drivers/nmea/messages.hpp): roll > 0 starboard down, pitch > 0
//     bow up, heading true; heave empty (navd does not estimate heave); roll/pitch sigma from
//     the NED tilt sigma rotated into the heading frame, heading sigma = sigma about down;
//     GNSS quality 1 when GNSS is in use else 0; INS status 1 (aligned; nothing is sent
//     before). A sigma above the encoder's 99 deg leaves that field empty.
//   - PRDID: see prdid_encoder.hpp.
// All of it refers to the reference point (reference_point.hpp).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "daemon/config/options.hpp"
#include "daemon/state/snapshot.hpp"
#include "drivers/nmea/messages.hpp"

namespace navd {

enum class SentenceType : std::uint8_t { gga, rmc, vtg, hdt, zda, gst, pashr, prdid };
const char* to_string(SentenceType t);
std::optional<SentenceType> sentence_type_from(std::string_view name);  ///< "GGA" ... "PRDID"

inline constexpr double kMinCourseSpeedMps = 0.05;
inline constexpr std::int64_t kMaxSolutionAgeNs = 1'000'000'000;
inline constexpr double kMaxSentenceRateHz = 100.0;  ///< the navigation rate: faster is a repeat

struct ScheduledSentence {
  SentenceType type = SentenceType::gga;
  std::int64_t period_ns = 1'000'000'000;
  drivers::nmea::TalkerId talker;
  std::optional<std::int64_t> last_slot;
};

/// The schedule for an output: its sentences, or the default set when the list is empty.
/// Throws std::invalid_argument naming the output and the entry (unknown type, rate not in
/// (0, 100] Hz, talker not two characters A-Z/0-9), for configuration time only.
std::vector<ScheduledSentence> make_schedule(const NmeaOutputOptions& opt);

/// Sentences appended by compose(): CR LF terminated, back to back.
struct NmeaBatch {
  std::string text;
  std::size_t sentences = 0;
  std::uint64_t refused = 0;  ///< sentences the encoder refused (implausible value)
  NmeaBatch() { text.reserve(2048); }  // > 8 sentences x 82 bytes: no reallocation
  void clear() {
    text.clear();
    sentences = 0;
    refused = 0;
  }
};

class NmeaComposer {
 public:
  /// Throws std::invalid_argument (make_schedule, or max_horizontal_sigma_m not > 0).
  explicit NmeaComposer(const NmeaOutputOptions& opt);

  /// Appends the sentences due for this snapshot. utc_unix_ns_of_solution: the UTC of the
  /// solution's time of validity (absent while UTC is unknown); now_ns: the caller's clock on
  /// the solution's time base (CLOCK_MONOTONIC live, the replayed clock in replay).
  void compose(const NavSnapshot& snap, std::optional<std::int64_t> utc_unix_ns_of_solution,
               std::int64_t now_ns, NmeaBatch& out);

  const std::vector<ScheduledSentence>& schedule() const { return schedule_; }

 private:
  std::vector<ScheduledSentence> schedule_;
  std::optional<bool> sched_on_utc_;  ///< the time base the slots were set on
  nav::Vec3 lever_b_m_;
  double max_horizontal_sigma_m_;
};

}  // namespace navd
