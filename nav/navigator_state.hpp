// SPDX-License-Identifier: Apache-2.0
// The navigator's complete state as plain named values, for a recording's checkpoint
// (daemon/app/state_marker.hpp): everything Navigator::Checkpoint copies for a roll-back (the
// filter's nominal state, its full covariance and the propagation pending in it, the latency
// history, the calibration manager with its stability window, the rejection and surface watches,
// the sound speed, the adaptive DVL noise, the solution with its counters). One list of fields
// (StateAccess in navigator_state.cpp) serves both directions, so what is written is what is read.
//
// Doubles are kept as doubles (the marker writes them as hex floats: exact, NaN and infinities
// included); integers (times in ns, counters) as int64. Configuration-derived members (gates,
// capacities, specs) are not state: the reader builds its navigator from the same configuration
// and a field whose size does not fit it is refused.
//
// Not carried: the delayed-measurement log and its roll-back checkpoints (a measurement older than
// max_latency_s whose time of validity is before the checkpoint is processed without a roll-back).
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace nav {

struct NavigatorState {
  /// Bumped when a field changes meaning; a reader refuses any other.
  static constexpr int kFormat = 1;
  int format = kFormat;
  std::map<std::string, std::vector<double>> reals;
  std::map<std::string, std::vector<std::int64_t>> integers;
  bool operator==(const NavigatorState&) const = default;
};

/// One walk over a state's fields, both ways. A reader throws std::invalid_argument naming the
/// field that is missing, has the wrong number of values or an impossible value.
class StateArchive {
 public:
  virtual ~StateArchive() = default;
  virtual bool reading() const = 0;
  virtual void reals(const std::string& name, double* v, std::size_t n) = 0;
  virtual void integers(const std::string& name, std::int64_t* v, std::size_t n) = 0;
};

/// One value of an integral, bool or enum type through the archive's int64 fields.
template <class T>
void archive_integer(StateArchive& a, const std::string& name, T& v) {
  auto x = static_cast<std::int64_t>(v);
  a.integers(name, &x, 1);
  v = static_cast<T>(x);
}
inline void archive_real(StateArchive& a, const std::string& name, double& v) { a.reals(name, &v, 1); }

class StateWriter final : public StateArchive {
 public:
  explicit StateWriter(NavigatorState& out) : out_(out) {}
  bool reading() const override { return false; }
  void reals(const std::string& name, double* v, std::size_t n) override { out_.reals[name].assign(v, v + n); }
  void integers(const std::string& name, std::int64_t* v, std::size_t n) override {
    out_.integers[name].assign(v, v + n);
  }

 private:
  NavigatorState& out_;
};

class StateReader final : public StateArchive {
 public:
  explicit StateReader(const NavigatorState& in) : in_(in) {}
  bool reading() const override { return true; }
  void reals(const std::string& name, double* v, std::size_t n) override;
  void integers(const std::string& name, std::int64_t* v, std::size_t n) override;
  /// Throws when the state has fields the walk did not read (another layout).
  void check_all_read() const;

 private:
  const NavigatorState& in_;
  std::size_t read_ = 0;
};

}  // namespace nav
