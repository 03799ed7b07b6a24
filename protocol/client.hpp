// SPDX-License-Identifier: Apache-2.0
// A small blocking client of the control socket (navctl, tests): connect to the Unix socket,
// send a request, wait for its reply while skipping telemetry lines and other replies, all
// with deadlines. POSIX sockets only, no exceptions. (The TUI has its own non-blocking client.)
#pragma once
#include <chrono>
#include <cstdint>
#include <string>

#include "protocol/reply.hpp"
#include "protocol/request.hpp"
#include "protocol/result.hpp"

namespace navd::protocol {

class Client {
 public:
  /// Longest line accepted from navd (a 4 h calibration history is a few MB).
  static constexpr std::size_t kMaxLineBytes = 64u << 20;

  static Result<Client> connect(const std::string& socket_path, std::chrono::milliseconds timeout);

  Client(Client&& other) noexcept;
  Client& operator=(Client&& other) noexcept;
  Client(const Client&) = delete;
  Client& operator=(const Client&) = delete;
  ~Client();

  /// Send `request` (its id replaced by the next free one) and wait for the reply with that id.
  /// A failure here is an I/O, protocol or timeout error; a refusal by navd is a Reply with ok false.
  Result<Reply> call(Request request, std::chrono::milliseconds timeout);
  /// Send one '\n'-terminated line as it is.
  Result<bool> send_line(const std::string& line, std::chrono::milliseconds timeout);
  /// The next line from navd without its '\n'.
  Result<std::string> read_line(std::chrono::milliseconds timeout);

 private:
  explicit Client(int fd) : fd_(fd) {}
  void close();

  int fd_ = -1;
  std::string buffer_;
  std::int64_t next_id_ = 1;
};

}  // namespace navd::protocol
