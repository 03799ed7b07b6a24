// SPDX-License-Identifier: Apache-2.0
#include "tui/render/terminal.hpp"

#include <langinfo.h>

#include <clocale>
#include <cstdlib>
#include <cstring>

#include <curses.h>

#include "tui/render/render_frame.hpp"

namespace navd::tui {

bool locale_is_utf8() {
  const char* cs = nl_langinfo(CODESET);
  return cs && (std::strcmp(cs, "UTF-8") == 0 || std::strcmp(cs, "utf8") == 0);
}

bool no_color_requested() {
  const char* v = std::getenv("NO_COLOR");
  return v && *v;
}

Terminal::Terminal(bool force_ascii) {
  std::setlocale(LC_ALL, "");
  caps_.utf8 = !force_ascii && locale_is_utf8();
  // A short escape delay so Esc cancels at once; ncurses reads ESCDELAY before initscr.
  set_escdelay(50);
  initscr();
  cbreak();
  noecho();
  nonl();
  keypad(stdscr, TRUE);
  nodelay(stdscr, TRUE);
  curs_set(0);
  caps_.colour = has_colors() && !no_color_requested();
  if (caps_.colour) {
    start_color();
    use_default_colors();
    init_style_colours();
  }
}

Terminal::~Terminal() { endwin(); }

int Terminal::width() const { return COLS; }
int Terminal::height() const { return LINES; }

std::optional<Terminal::Key> Terminal::read_key() {
  const int c = getch();
  if (c == ERR) return std::nullopt;
  Key k;
  switch (c) {
    case KEY_RESIZE: k.resize = true; break;
    case KEY_LEFT: k.code = kKeyLeft; break;
    case KEY_RIGHT: k.code = kKeyRight; break;
    case KEY_ENTER: case '\r': case '\n': k.code = kKeyEnter; break;
    default: k.code = c; break;
  }
  return k;
}

}  // namespace navd::tui
