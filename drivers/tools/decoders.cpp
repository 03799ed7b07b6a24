#include "drivers/tools/decoders.hpp"

#include <algorithm>

namespace drivers::tools {
namespace {

std::vector<DecoderInfo>& registry() {
  static std::vector<DecoderInfo> r;  // constructed on first use (static init order safe)
  return r;
}

}  // namespace

bool register_decoder(DecoderInfo info) {
  registry().push_back(std::move(info));
  return true;
}

std::vector<DecoderInfo> registered_decoders() {
  auto r = registry();
  std::sort(r.begin(), r.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  return r;
}

nlohmann::json counters_json(const RejectCounters& c) {
  nlohmann::json j;
  j["good"] = c.good();
  c.for_each([&](std::string_view name, std::uint64_t n) { j[std::string(name)] = n; });
  return j;
}

}  // namespace drivers::tools
