// SPDX-License-Identifier: Apache-2.0
// One configuration problem, located in the file, and the list the loader collects them in.
#pragma once
#include <string>
#include <vector>

namespace navd {

struct ConfigError {
  std::string file;
  int line = 0;    ///< 1-based; 0 when the problem has no place in the file (unreadable file)
  int column = 0;  ///< 1-based; 0 when unknown
  std::string key; ///< dotted TOML path, e.g. sensor[1].transport.baud; empty for the whole file
  std::string message;
  /// "file:line:col: key: message"; the parts that are unknown are left out.
  std::string to_string() const;
};

/// Collects errors of one file, so that every problem is reported, not only the first.
class ErrorList {
 public:
  explicit ErrorList(std::string file) : file_(std::move(file)) {}
  void add(int line, int column, std::string key, std::string message);
  const std::string& file() const { return file_; }
  const std::vector<ConfigError>& errors() const { return errors_; }
  std::vector<ConfigError> take() { return std::move(errors_); }
  bool empty() const { return errors_.empty(); }

 private:
  std::string file_;
  std::vector<ConfigError> errors_;
};

}  // namespace navd
