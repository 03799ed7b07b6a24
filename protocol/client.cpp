// SPDX-License-Identifier: Apache-2.0
#include "protocol/client.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <thread>

#include "drivers/common/errno_text.hpp"

namespace navd::protocol {

namespace {
using Clock = std::chrono::steady_clock;

int remaining_ms(Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  return left < 0 ? 0 : static_cast<int>(left);
}

}  // namespace

Result<Client> Client::connect(const std::string& socket_path, std::chrono::milliseconds timeout) {
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  if (socket_path.empty() || socket_path.size() >= sizeof(addr.sun_path))
    return Result<Client>::failure("socket path \"" + socket_path + "\" is empty or longer than " +
                                   std::to_string(sizeof(addr.sun_path) - 1) + " bytes");
  std::memcpy(addr.sun_path, socket_path.c_str(), socket_path.size() + 1);
  const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (fd < 0) return Result<Client>::failure(drivers::errno_text("socket", errno));
  Client client(fd);
  const auto deadline = Clock::now() + timeout;
  // A Unix stream connect either completes at once or fails with EAGAIN while the listen
  // backlog is full (unix(7)); retry that until the deadline.
  while (::connect(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof(addr)) != 0) {
    if (errno == EINTR) continue;
    if (errno == EAGAIN && Clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      continue;
    }
    return Result<Client>::failure("cannot connect to " + socket_path + ": " + drivers::errno_text(errno));
  }
  return Result<Client>::success(std::move(client));
}

Client::Client(Client&& other) noexcept : fd_(other.fd_), buffer_(std::move(other.buffer_)), next_id_(other.next_id_) {
  other.fd_ = -1;
}

Client& Client::operator=(Client&& other) noexcept {
  if (this != &other) {
    close();
    fd_ = other.fd_;
    buffer_ = std::move(other.buffer_);
    next_id_ = other.next_id_;
    other.fd_ = -1;
  }
  return *this;
}

Client::~Client() { close(); }

void Client::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

Result<bool> Client::send_line(const std::string& line, std::chrono::milliseconds timeout) {
  if (fd_ < 0) return Result<bool>::failure("not connected");
  const auto deadline = Clock::now() + timeout;
  std::size_t sent = 0;
  while (sent < line.size()) {
    const ssize_t n = ::send(fd_, line.data() + sent, line.size() - sent, MSG_NOSIGNAL);
    if (n > 0) {
      sent += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      pollfd p{fd_, POLLOUT, 0};
      const int left = remaining_ms(deadline);
      if (left == 0 || ::poll(&p, 1, left) == 0) return Result<bool>::failure("timed out sending to navd");
      continue;
    }
    return Result<bool>::failure(drivers::errno_text("send to navd", errno));
  }
  return Result<bool>::success(true);
}

Result<std::string> Client::read_line(std::chrono::milliseconds timeout) {
  if (fd_ < 0) return Result<std::string>::failure("not connected");
  const auto deadline = Clock::now() + timeout;
  std::size_t scanned = 0;
  for (;;) {
    const std::size_t nl = buffer_.find('\n', scanned);
    if (nl != std::string::npos) {
      std::string line = buffer_.substr(0, nl);
      buffer_.erase(0, nl + 1);
      return Result<std::string>::success(std::move(line));
    }
    scanned = buffer_.size();
    if (buffer_.size() > kMaxLineBytes) return Result<std::string>::failure("line from navd longer than " + std::to_string(kMaxLineBytes) + " bytes");
    char chunk[65536];
    const ssize_t n = ::recv(fd_, chunk, sizeof(chunk), 0);
    if (n > 0) {
      buffer_.append(chunk, static_cast<std::size_t>(n));
      continue;
    }
    if (n == 0) return Result<std::string>::failure("navd closed the connection");
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) {
      pollfd p{fd_, POLLIN, 0};
      const int left = remaining_ms(deadline);
      if (left == 0 || ::poll(&p, 1, left) == 0) return Result<std::string>::failure("timed out waiting for navd");
      continue;
    }
    return Result<std::string>::failure(drivers::errno_text("read from navd", errno));
  }
}

Result<Reply> Client::call(Request request, std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  request.id = next_id_++;
  Result<bool> sent = send_line(request_line(request), timeout);
  if (!sent) return Result<Reply>::failure(sent.error());
  for (;;) {
    Result<std::string> line = read_line(std::chrono::milliseconds(remaining_ms(deadline)));
    if (!line) return Result<Reply>::failure(line.error());
    Result<ServerMessage> m = parse_server_line(line.value());
    if (!m) return Result<Reply>::failure("unreadable message from navd: " + m.error());
    if (m->type != ServerMessage::Type::reply) continue;
    // A reply without an id answers a line navd could not read: ours, since we send one at a time.
    if (!m->reply.id || *m->reply.id == request.id) return Result<Reply>::success(std::move(m.value().reply));
  }
}

}  // namespace navd::protocol
