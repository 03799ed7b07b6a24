// SPDX-License-Identifier: Apache-2.0
// The ncurses terminal: set up and torn down with the object, what it can do (UTF-8 from the
// locale, colour only when the terminal has it and NO_COLOR is unset; docs/tui.md), and keys
// translated to the view model's codes.
#pragma once
#include <optional>

#include "tui/model/view_model.hpp"

namespace navd::tui {

class Terminal {
 public:
  /// `force_ascii`: ASCII glyphs even in a UTF-8 locale.
  explicit Terminal(bool force_ascii);
  ~Terminal();
  Terminal(const Terminal&) = delete;
  Terminal& operator=(const Terminal&) = delete;

  const Capabilities& caps() const { return caps_; }
  int width() const;
  int height() const;

  struct Key {
    bool resize = false;
    int code = 0;  ///< view model key code when not a resize
  };
  /// The next key without waiting, if any.
  std::optional<Key> read_key();

 private:
  Capabilities caps_;
};

/// UTF-8 when the locale's codeset says so (after setlocale(LC_ALL, "")).
bool locale_is_utf8();
/// NO_COLOR set to anything non-empty (https://no-color.org).
bool no_color_requested();

}  // namespace navd::tui
