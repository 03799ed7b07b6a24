// SPDX-License-Identifier: Apache-2.0
// A value or the reason there is none: what every parse and client call returns instead of
// throwing (the TUI and the daemon's I/O loop must never see an exception from the protocol).
#pragma once
#include <optional>
#include <string>
#include <utility>

namespace navd::protocol {

template <class T>
class Result {
 public:
  static Result success(T value) {
    Result r;
    r.value_ = std::move(value);
    return r;
  }
  static Result failure(std::string error) {
    Result r;
    r.error_ = std::move(error);
    return r;
  }
  bool ok() const { return value_.has_value(); }
  explicit operator bool() const { return ok(); }
  const T& value() const& { return *value_; }
  T& value() & { return *value_; }
  T&& value() && { return std::move(*value_); }
  const T* operator->() const { return &*value_; }
  T* operator->() { return &*value_; }
  const std::string& error() const { return error_; }

 private:
  Result() = default;
  std::optional<T> value_;
  std::string error_;
};

}  // namespace navd::protocol
