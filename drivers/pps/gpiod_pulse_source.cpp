// SPDX-License-Identifier: Apache-2.0
#include "drivers/pps/gpiod_pulse_source.hpp"

#include <gpiod.h>
#include <poll.h>

#include <cerrno>
#include <cstring>

#include "drivers/common/errno_text.hpp"

namespace drivers {
namespace {

class GpiodPulseSource final : public PulseSource {
 public:
  GpiodPulseSource(gpiod_chip* chip, gpiod_line* line, const GpiodPulseOptions& opt)
      : chip_(chip), line_(line), fd_(gpiod_line_event_get_fd(line)), clock_(opt.clock),
        name_("gpio:" + opt.chip + ":" + std::to_string(opt.line)) {}
  ~GpiodPulseSource() override {
    gpiod_line_release(line_);
    gpiod_chip_close(chip_);  // closes the event fd too: Asio must have release()d it
  }
  int fd() const override { return fd_; }
  std::string_view name() const override { return name_; }
  PulseClock clock() const override { return clock_; }

  std::optional<PulseEdge> read(std::error_code& ec) override {
    ec.clear();
    pollfd p{fd_, POLLIN, 0};
    const int r = ::poll(&p, 1, 0);  // gpiod_line_event_read_fd blocks: read only when ready
    if (r < 0) { ec.assign(errno, std::generic_category()); return std::nullopt; }
    if (r == 0) return std::nullopt;
    gpiod_line_event ev{};
    if (gpiod_line_event_read_fd(fd_, &ev) != 0) {
      ec.assign(errno, std::generic_category());
      return std::nullopt;
    }
    if (ev.event_type != GPIOD_LINE_EVENT_RISING_EDGE) return std::nullopt;
    return PulseEdge{static_cast<std::int64_t>(ev.ts.tv_sec) * 1'000'000'000 + ev.ts.tv_nsec, clock_, ++count_};
  }

 private:
  gpiod_chip* chip_;
  gpiod_line* line_;
  int fd_;
  PulseClock clock_;
  std::string name_;
  std::uint64_t count_ = 0;
};

}  // namespace

PulseSourceOpen open_gpiod_pulse_source(const GpiodPulseOptions& opt) {
  const bool is_path = !opt.chip.empty() && opt.chip.front() == '/';
  gpiod_chip* chip = is_path ? gpiod_chip_open(opt.chip.c_str()) : gpiod_chip_open_by_name(opt.chip.c_str());
  if (!chip) return {nullptr, "gpio chip " + opt.chip + ": " + errno_text(errno)};
  gpiod_line* line = gpiod_chip_get_line(chip, opt.line);
  if (!line) {
    const int e = errno;
    gpiod_chip_close(chip);
    return {nullptr, "gpio " + opt.chip + " line " + std::to_string(opt.line) + ": " + errno_text(e)};
  }
  if (gpiod_line_request_rising_edge_events(line, opt.consumer.c_str()) != 0) {
    const int e = errno;  // EBUSY: another consumer holds the line
    gpiod_chip_close(chip);
    return {nullptr, "gpio " + opt.chip + " line " + std::to_string(opt.line) + " edge request: " + errno_text(e)};
  }
  if (gpiod_line_event_get_fd(line) < 0) {
    const int e = errno;
    gpiod_line_release(line);
    gpiod_chip_close(chip);
    return {nullptr, "gpio " + opt.chip + " event fd: " + errno_text(e)};
  }
  return {std::make_unique<GpiodPulseSource>(chip, line, opt), {}};
}

}  // namespace drivers
