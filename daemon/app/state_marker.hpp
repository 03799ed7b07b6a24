// SPDX-License-Identifier: Apache-2.0
// A checkpoint of the navigation at the start of a recording made mid-run (navctl record start,
// SIGHUP, a rotation to a new file), so that a replay of that file (navd --replay, navpost smooth)
// continues from it instead of aligning again.
//
// Version 2 (state_marker(solution, exact)) carries the engine's exact state (EngineState: the
// filter's nominal state and full covariance with the propagation pending in it, the latency
// history, the calibration manager mid-run, the secondary states, the rejection watches, the
// engine's own) taken on the navigation thread right after an IMU step with nothing held: the
// replay restores it and ignores the file's inputs that are already in it (nav_engine.hpp,
// restore_state), so it continues as the whole recording's replay does, to round-off. Doubles are
// hex floats (exact, NaN included). It also carries version 1's fields.
//
// Version 1 (state_marker(solution), older navd) holds the nominal state, its diagonal sigmas
// and the IMU biases: the replay initializes the filter there (a diagonal P, the start marker's
// calibration). A version-2 marker whose exact part does not fit this navd (another layout or
// configuration, damage) falls back to its version-1 fields, with the reason.
//
// The I/O side's part (the IMU and UTC clock models, the GNSS decoder's pending GST) is taken at
// the cut itself and written there as a cut marker (cut_marker); the state marker names it, and a
// replay drops the records before it. Not carried: the parsers' partial frames at the cut.
#pragma once
#include <optional>
#include <string>
#include <string_view>

#include "daemon/core/nav_engine.hpp"
#include "nav/navigator.hpp"
#include "nav/solution.hpp"

namespace navd {

/// Version 1; nothing when the solution is not navigating (there is no state worth resuming from).
std::optional<std::string> state_marker(const nav::Solution& s);
/// Version 2: `s` is the solution of the state `exact` (NavEngine::save_held_state).
std::optional<std::string> state_marker(const nav::Solution& s, const EngineState& exact);
/// The same, completing the cut marker `cut_id` (its channels' state).
std::optional<std::string> state_marker(const nav::Solution& s, const EngineState& exact, std::uint64_t cut_id);

/// The I/O side's part of a version-2 checkpoint, written at the cut itself (the records after
/// it follow that state): the clock models and decoders (EngineState::channels), and the id the
/// state marker that completes it names.
std::string cut_marker(std::uint64_t id, const nav::NavigatorState& channels);
struct ParsedCutMarker {
  std::uint64_t id = 0;
  nav::NavigatorState channels;
};
/// Nothing when `text` is not a cut marker; `error` says why one that begins like it is not.
std::optional<ParsedCutMarker> parse_cut_marker(std::string_view text, std::string* error = nullptr);

struct ParsedStateMarker {
  int version = 1;
  nav::InitialState initial;          ///< version 1's fields (every version has them)
  std::optional<EngineState> exact;   ///< version 2's exact state when it reads back whole
  std::string exact_error;            ///< why a version-2 marker's exact state was not read
  std::optional<std::uint64_t> cut_id;  ///< the cut marker it completes
};

/// Nothing when `text` is not a state marker; `error` (when given) says why a text that begins
/// like one is not.
std::optional<ParsedStateMarker> parse_state_marker_full(std::string_view text, std::string* error = nullptr);
/// The version-1 fields of any version.
std::optional<nav::InitialState> parse_state_marker(std::string_view text);

}  // namespace navd
