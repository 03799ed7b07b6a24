// SPDX-License-Identifier: Apache-2.0
// navtui in a detached tmux pane for the end-to-end tests (docs/tui.md, "Testing a TUI"): the
// real program at a fixed size, driven with send-keys and read with capture-pane; and the
// screens file the captures are written to (the text screenshots in docs/tui.md).
#pragma once
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace navd::tui::test {

inline std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

inline std::string run_output(const std::string& cmd) {
  std::string out;
  if (FILE* p = ::popen(cmd.c_str(), "r")) {
    char buf[4096];
    for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
    ::pclose(p);
  }
  return out;
}

/// One tmux server on a private socket in `dir` running `navtui args` in a w x h pane, without
/// colour (NO_COLOR) under `locale`; killed on destruction.
class Tmux {
 public:
  Tmux(const std::string& dir, int w, int h, const std::string& locale, const std::string& args)
      : base_(std::string("LC_ALL=") + locale + " " + TMUX_PATH + " -u -S " + quote(dir + "/tmux-" + std::to_string(w) + ".sock")) {
    inner_ = "env LC_ALL=" + locale + " NO_COLOR=1 " + quote(NAVTUI_PATH) + " " + args + "; sleep 30";
    ok_ = std::system((base_ + " -f /dev/null new-session -d -s t -x " + std::to_string(w) + " -y " + std::to_string(h) + " " +
                       quote(inner_)).c_str()) == 0;
  }
  /// Kill navtui and start it again in the same pane (a pilot whose ssh session dropped).
  bool respawn() const { return std::system((base_ + " respawn-pane -k -t t " + quote(inner_)).c_str()) == 0; }
  ~Tmux() { std::system((base_ + " kill-server 2>/dev/null").c_str()); }
  Tmux(const Tmux&) = delete;
  Tmux& operator=(const Tmux&) = delete;
  bool ok() const { return ok_; }
  std::string capture() const { return run_output(base_ + " capture-pane -p -t t"); }
  void keys(const std::string& k, int times = 1) const {
    std::system((base_ + " send-keys -t t -N " + std::to_string(times) + " " + k).c_str());
  }
  /// Until the screen shows `text` (a generous deadline: a hang fails, a slow machine does not).
  bool wait_for(const std::string& text, std::chrono::seconds timeout = std::chrono::seconds(30)) const {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      if (capture().find(text) != std::string::npos) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
  }

 private:
  std::string base_;
  std::string inner_;
  bool ok_ = false;
};

/// The screens a test asserted on, in SCREENS_DIR/screens_<name>.txt and kept for the doc.
class Screens {
 public:
  explicit Screens(const std::string& name) : name_(name), out_(std::string(SCREENS_DIR) + "/screens_" + name + ".txt") {}
  void add(const std::string& title, const std::string& screen) {
    out_ << "### " << title << "\n\n```\n" << screen << "```\n\n";
    out_.flush();
    shots_.push_back({title, screen});
  }
  const std::string& name() const { return name_; }
  const std::vector<std::pair<std::string, std::string>>& shots() const { return shots_; }

 private:
  std::string name_;
  std::ofstream out_;
  std::vector<std::pair<std::string, std::string>> shots_;
};

inline bool has(const std::string& s, const std::string& t) { return s.find(t) != std::string::npos; }

/// Cells holding a braille glyph with at least one dot (U+2801..U+28FF).
inline int braille_cells(const std::string& s) {
  int n = 0;
  for (std::size_t i = 0; i + 2 < s.size(); ++i)
    if (static_cast<unsigned char>(s[i]) == 0xE2 && (static_cast<unsigned char>(s[i + 1]) & 0xFC) == 0xA0 &&
        !(static_cast<unsigned char>(s[i + 1]) == 0xA0 && static_cast<unsigned char>(s[i + 2]) == 0x80))
      ++n;
  return n;
}

inline bool has_braille(const std::string& s) { return braille_cells(s) > 0; }

}  // namespace navd::tui::test
