// SPDX-License-Identifier: Apache-2.0
// A fixed-key JSON scanner over the bytes of one line, feeding the collector: the
// zero-allocation path for the Water Linked reports (a DVL sends 4-26 of them a second).
// Strict and narrow on purpose: RFC 8259 grammar, strings of printable ASCII without escapes,
// integers that fit 64 bits, doubles that fit. Anything else it hands back undecided, and
// nlohmann-json (the general parser) decides, so both give the same answer on every line.
#pragma once

#include <string_view>

#include "drivers/dvl/wl_json_collector.hpp"

namespace drivers::dvl::detail {

enum class Scan : bool { decided, undecided };

/// decided: `line` is one well-formed JSON value whose events went to `c` (which may still
/// have found a field out of shape: c.bad). undecided: `c` is to be discarded.
Scan scan_wl_json(std::string_view line, WlCollector& c) noexcept;

}  // namespace drivers::dvl::detail
