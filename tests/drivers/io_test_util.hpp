// SPDX-License-Identifier: Apache-2.0
// Test helper shared by the transport and PPS tests: run an io_context
// until a condition holds or a timeout passes.
#pragma once

#include <chrono>

#include <boost/asio/io_context.hpp>

namespace io_test {

/// Runs `io` in 5 ms slices until done() or `timeout`; false on timeout.
template <class Pred>
bool run_until(boost::asio::io_context& io, Pred done, std::chrono::milliseconds timeout) {
  using namespace std::chrono_literals;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    if (io.stopped()) io.restart();
    io.run_for(5ms);
  }
  return true;
}

}  // namespace io_test
