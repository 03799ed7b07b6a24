// SPDX-License-Identifier: Apache-2.0
#include "daemon/control/control_session.hpp"

#include <boost/asio/buffer.hpp>
#include <boost/asio/write.hpp>

namespace navd {

ControlSession::ControlSession(Socket socket, SessionOwner& owner, PeerInfo peer, std::size_t max_line_bytes,
                               std::size_t max_backlog_bytes)
    : socket_(std::move(socket)),
      owner_(&owner),
      peer_(std::move(peer)),
      lines_(max_line_bytes),
      max_backlog_bytes_(max_backlog_bytes) {}

void ControlSession::start() { read_more(); }

void ControlSession::read_more() {
  if (closed_ || reading_ || stop_reading_ || backlog_bytes_ > max_backlog_bytes_) return;
  reading_ = true;
  socket_.async_read_some(boost::asio::buffer(read_buf_),
                          [self = shared_from_this()](const boost::system::error_code& ec, std::size_t n) {
                            self->reading_ = false;
                            if (self->closed_) return;
                            if (ec) {
                              // EOF, reset or our own close: the connection is over (a client
                              // that half-closes after its last request still gets its replies).
                              if (ec == boost::asio::error::eof && (self->writing_ || !self->out_.empty())) {
                                self->close_after_flush();
                              } else {
                                self->close();
                              }
                              return;
                            }
                            self->on_read(n);
                          });
}

void ControlSession::on_read(std::size_t n) {
  lines_.append(std::string_view(read_buf_.data(), n));
  while (!closed_ && !stop_reading_) {
    std::optional<std::string> line = lines_.next_line();
    if (!line) break;
    if (owner_ != nullptr) owner_->on_line(shared_from_this(), *line);
  }
  if (!closed_ && !stop_reading_ && lines_.oversize()) {
    stop_reading_ = true;
    if (owner_ != nullptr) owner_->on_oversize(shared_from_this());
    return;
  }
  read_more();
}

void ControlSession::send(std::shared_ptr<const std::string> line) {
  if (closed_ || line == nullptr || line->empty()) return;
  backlog_bytes_ += line->size();
  out_.push_back(std::move(line));
  write_next();
}

void ControlSession::write_next() {
  if (closed_ || writing_) return;
  if (out_.empty()) {
    if (close_after_flush_) close();
    return;
  }
  writing_ = true;
  boost::asio::async_write(socket_, boost::asio::buffer(*out_.front()),
                           [self = shared_from_this()](const boost::system::error_code& ec, std::size_t n) {
                             self->writing_ = false;
                             // A completion queued before close() may still arrive: out_ is gone.
                             if (self->closed_) return;
                             if (ec) {
                               self->close();
                               return;
                             }
                             self->on_written(n);
                           });
}

void ControlSession::on_written(std::size_t n) {
  if (out_.empty()) return;
  backlog_bytes_ -= std::min(backlog_bytes_, n);
  out_.pop_front();
  write_next();
  read_more();
}

void ControlSession::close_after_flush() {
  stop_reading_ = true;
  close_after_flush_ = true;
  if (!writing_ && out_.empty()) close();
}

void ControlSession::close() {
  if (closed_) return;
  closed_ = true;
  boost::system::error_code ignored;
  socket_.shutdown(Socket::shutdown_both, ignored);
  socket_.close(ignored);
  // out_ stays until the session dies: an aborted write may still refer to its front line.
  backlog_bytes_ = 0;
  if (owner_ != nullptr) owner_->on_closed(shared_from_this());
}

}  // namespace navd
