// SPDX-License-Identifier: Apache-2.0
#include "daemon/config/config_error.hpp"

namespace navd {

std::string ConfigError::to_string() const {
  std::string s = file;
  if (line > 0) {
    s += ':' + std::to_string(line);
    if (column > 0) s += ':' + std::to_string(column);
  }
  s += ": ";
  if (!key.empty()) s += key + ": ";
  s += message;
  return s;
}

void ErrorList::add(int line, int column, std::string key, std::string message) {
  errors_.push_back(ConfigError{file_, line, column, std::move(key), std::move(message)});
}

}  // namespace navd
