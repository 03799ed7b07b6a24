// SPDX-License-Identifier: Apache-2.0
#include "daemon/app/nav_event_wait.hpp"

namespace navd {

NavEventWait::~NavEventWait() {
  if (sd_.is_open()) static_cast<void>(sd_.release());  // NavThread owns the eventfd
}

bool NavEventWait::start(NavThread& nav, std::function<void()> on_event) {
  if (nav.notify_fd() < 0) return false;
  nav_ = &nav;
  on_event_ = std::move(on_event);
  sd_.assign(nav.notify_fd());
  arm();
  return true;
}

void NavEventWait::stop() {
  stopped_ = true;
  if (!sd_.is_open()) return;
  boost::system::error_code ec;
  sd_.cancel(ec);
  static_cast<void>(sd_.release());  // NavThread closes its eventfd
}

void NavEventWait::arm() {
  sd_.async_wait(boost::asio::posix::stream_descriptor::wait_read, [this](const boost::system::error_code& ec) {
    if (ec || stopped_) return;
    nav_->clear_notification();
    on_event_();
    arm();
  });
}

}  // namespace navd
