// SPDX-License-Identifier: Apache-2.0
#include "daemon/output/step_outputs.hpp"

#include <stdexcept>

namespace navd {

StepOutputs::StepOutputs(const std::vector<NmeaOutputOptions>& outputs) {
  composers_.reserve(outputs.size());
  for (const NmeaOutputOptions& o : outputs) {
    try {
      composers_.emplace_back(NmeaComposer(o));
    } catch (const std::invalid_argument&) {
      composers_.emplace_back(std::nullopt);
    }
  }
}

}  // namespace navd
