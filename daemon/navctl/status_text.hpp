// SPDX-License-Identifier: Apache-2.0
// navctl's human-readable views of a Status: the multi-line summary of `navctl status` and the
// one-line form of `navctl watch`.
#pragma once
#include <string>

#include "protocol/status.hpp"

namespace navd::navctl {

std::string status_summary(const protocol::Status& s);
std::string status_line(const protocol::Status& s);

}  // namespace navd::navctl
