// SPDX-License-Identifier: Apache-2.0
#include "daemon/record/durable_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>

#include "drivers/common/errno_text.hpp"

namespace navd::record {
namespace {

using drivers::errno_text;

bool write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = ENOSPC;
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

std::string write_durably(const std::string& path, const std::string& temp, const std::string& text) {
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return errno_text("cannot create " + temp, errno);
  if (!write_all(fd, text) || ::fsync(fd) != 0) {
    const std::string m = errno_text("cannot write " + temp, errno);
    ::close(fd);
    ::unlink(temp.c_str());
    return m;
  }
  if (::close(fd) != 0) {
    const std::string m = errno_text("cannot write " + temp, errno);
    ::unlink(temp.c_str());
    return m;
  }
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    const std::string m = errno_text("cannot rename " + temp + " to " + path, errno);
    ::unlink(temp.c_str());
    return m;
  }
  const std::filesystem::path target(path);
  const std::filesystem::path dir = target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd < 0 || ::fsync(dfd) != 0) {
    const std::string m = errno_text("wrote " + path + " but cannot sync " + dir.string(), errno);
    if (dfd >= 0) ::close(dfd);
    return m;
  }
  ::close(dfd);
  return {};
}

std::optional<std::string> read_small_file(const std::string& path, std::size_t max_bytes, std::string* error) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    *error = errno_text(path + ": cannot open", errno);
    return std::nullopt;
  }
  std::string text;
  char buf[16384];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      *error = errno_text(path + ": cannot read", errno);
      ::close(fd);
      return std::nullopt;
    }
    if (n == 0) break;
    text.append(buf, static_cast<std::size_t>(n));
    if (text.size() > max_bytes) {
      *error = path + ": too large to be one of navd's files";
      ::close(fd);
      return std::nullopt;
    }
  }
  ::close(fd);
  return text;
}

}  // namespace navd::record
