// SPDX-License-Identifier: Apache-2.0
#include "tui/model/view_model.hpp"

#include <algorithm>
#include <numeric>

#include "tui/model/canvas.hpp"
#include "tui/model/format.hpp"
#include "tui/model/panels.hpp"

namespace navd::tui {

std::string Line::text() const {
  std::string t;
  for (const Span& s : spans) t += s.text;
  return t;
}

const Panel* Frame::panel(const std::string& id) const {
  for (const Panel& p : panels)
    if (p.id == id) return &p;
  return nullptr;
}

namespace detail {

Panel make_panel(std::string id, std::string title, Rect r) {
  Panel p;
  p.id = std::move(id);
  p.title = std::move(title);
  p.row = r.row;
  p.col = r.col;
  p.width = r.width;
  p.height = r.height;
  return p;
}

std::vector<Panel> stack(const Ctx& ctx, const std::vector<PanelSpec>& specs, Rect area) {
  std::vector<std::size_t> by_priority(specs.size());
  std::iota(by_priority.begin(), by_priority.end(), 0);
  std::stable_sort(by_priority.begin(), by_priority.end(),
                   [&](std::size_t a, std::size_t b) { return specs[a].priority < specs[b].priority; });
  std::vector<int> rows(specs.size(), 0);
  int used = 0;
  for (std::size_t i : by_priority) {
    if (used + specs[i].min_h > area.height) continue;  // dropped: the least important go first
    rows[i] = specs[i].min_h;
    used += rows[i];
  }
  auto extra = [&](std::size_t i) { return specs[i].extra_priority < 0 ? specs[i].priority : specs[i].extra_priority; };
  std::stable_sort(by_priority.begin(), by_priority.end(), [&](std::size_t a, std::size_t b) { return extra(a) < extra(b); });
  for (std::size_t i : by_priority) {
    if (rows[i] == 0 || specs[i].want_h < 0) continue;
    const int more = std::min(specs[i].want_h - rows[i], area.height - used);
    if (more > 0) {
      rows[i] += more;
      used += more;
    }
  }
  for (std::size_t i : by_priority)
    if (rows[i] > 0 && specs[i].want_h < 0) {
      rows[i] += area.height - used;
      used = area.height;
      break;
    }
  std::vector<Panel> out;
  int row = area.row;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    if (rows[i] == 0) continue;
    out.push_back(specs[i].build(ctx, Rect{row, area.col, area.width, rows[i]}));
    row += rows[i];
  }
  return out;
}

}  // namespace detail

namespace {

using namespace detail;

const char* step_name(Step s) {
  switch (s) {
    case Step::prechecks: return "Pre-checks";
    case Step::manoeuvre: return "Manoeuvre";
    case Step::convergence: return "Convergence";
    case Step::decision: return "Decision";
  }
  return "";
}

// The tail of `path` in at most `width` columns, "..." in front when cut: the file name is what
// tells two sockets or recordings apart.
std::string left_elided(const std::string& path, int width, bool utf8) {
  if (display_width(path) <= width) return path;
  const std::string dots = utf8 ? "…" : "...";
  const int keep = width - display_width(dots);
  if (keep <= 0) return truncate(dots, std::max(0, width));
  std::size_t start = path.size();
  for (int cols = 0; start > 0 && cols < keep;) {
    --start;
    if ((static_cast<unsigned char>(path[start]) & 0xC0) != 0x80) ++cols;
  }
  return dots + path.substr(start);
}

// What the pilot looks at first, then where the data come from, in one row: the screen and the
// connection's state always show; a long socket or file path gives way from its left, then the
// detail from its right, each marked with an ellipsis, so nothing is cut unseen.
Line header(const Ctx& ctx) {
  const ViewInputs& in = ctx.in;
  const bool replay = in.conn.state == Connection::State::replay || in.conn.state == Connection::State::replay_ended;
  Line h;
  h.add("navtui ", Style::title);
  if (in.ui->screen == Screen::overview) h.add("Overview", Style::selected);
  else h.add("Calibration " + std::to_string(static_cast<int>(in.ui->step)) + "/4 " + step_name(in.ui->step), Style::selected);
  // A replay is read-only by nature; the word "replay" says so.
  if (in.conn.read_only && !replay) h.add("  READ-ONLY", Style::warn);
  h.add("  |  ");
  std::string state;
  Style style = Style::warn;
  switch (in.conn.state) {
    case Connection::State::connecting: state = "connecting to "; break;
    case Connection::State::connected: state = "connected "; style = Style::ok; break;
    case Connection::State::reconnecting: state = "reconnecting to "; style = Style::bad; break;
    case Connection::State::replay: state = "replay "; break;
    case Connection::State::replay_ended: state = "replay ended "; break;
  }
  std::string detail = in.conn.detail.empty() ? std::string() : " (" + in.conn.detail + ")";
  const std::string dots = ctx.utf8 ? "…" : "...";
  const int fixed_cols = display_width(h.text()) + display_width(state);
  const int path_room = in.width - fixed_cols - display_width(detail);
  constexpr int kMinPath = 8;  // "…/x.sock": less than this says nothing
  std::string path = left_elided(in.conn.source, path_room, ctx.utf8);
  if (path_room < kMinPath) {  // no room for a useful path: the state and the detail alone
    path.clear();
    if (state.ends_with(" to ")) state.resize(state.size() - 4);
    else if (state.ends_with(" ")) state.pop_back();
  }
  const int detail_room = in.width - display_width(h.text()) - display_width(state) - display_width(path);
  if (display_width(detail) > detail_room)
    detail = detail_room > display_width(dots) ? truncate(detail, detail_room - display_width(dots)) + dots : std::string();
  h.add(state + path, style);
  if (!detail.empty()) h.add(detail, Style::dim);
  return h;
}

// The bottom row: the keys of what is on screen first; when they do not all fit, the ones help
// (?) also lists give way, the least needed first, so no key is cut in half.
Line keys(const Ctx& ctx) {
  const UiState& ui = *ctx.in.ui;
  const bool replay = ctx.in.conn.state == Connection::State::replay || ctx.in.conn.state == Connection::State::replay_ended;
  struct Key {
    std::string key, what;
    int drop = 0;  ///< 0: always shown; else the order in which it gives way (1 first)
  };
  std::vector<Key> list;
  if (ui.confirm != Confirm::none) {
    list = {{"y", "yes, send it"}, {"n", "cancel"}};
  } else {
    const bool decision = ui.screen == Screen::wizard && ui.step == Step::decision;
    if (decision) list = {{"a b g k", "toggle"}, {"Enter", "accept"}, {"F", "force"}, {"x", "reject"}};
    list.push_back({"q", "quit"});
    list.push_back({"?", "help"});
    list.push_back({ui.screen == Screen::overview ? "w" : "o", ui.screen == Screen::overview ? "wizard" : "overview", 1});
    list.push_back({ctx.utf8 ? "1-4 ←→" : "1-4 </>", "step", 2});
    list.push_back({"s", decision ? "restart" : "restart cal", 3});
    if (replay) list.push_back({"space n", "pause/step", 4});
  }
  auto width = [](const std::vector<Key>& l) {
    int w = 0;
    for (const Key& k : l) w += display_width(k.key) + 1 + display_width(k.what) + 2;
    return w - 2;
  };
  for (int rank = 1; width(list) > ctx.in.width && rank <= 4; ++rank)
    std::erase_if(list, [rank](const Key& k) { return k.drop == rank; });
  Line k;
  for (std::size_t i = 0; i < list.size(); ++i) k.add(list[i].key, Style::key).add(" " + list[i].what + (i + 1 < list.size() ? "  " : ""));
  return k;
}

Overlay help(const Ctx& ctx) {
  Overlay o;
  o.title = "Keys";
  const std::string arrows = ctx.utf8 ? "← →" : "< >";
  for (const char* l : {"o        overview: solution, sensors, time sync, outputs, warnings",
                        "w        calibration wizard",
                        "1 2 3 4  wizard step: pre-checks, manoeuvre, convergence, decision"})
    o.lines.emplace_back(l);
  o.lines.emplace_back(pad_right(arrows, 9) + "previous / next wizard step");
  for (const char* l : {"a b g k  (decision) accept toggle for alpha, beta, gamma, k",
                        "Enter    (decision) accept the ticked parameters: asks to confirm",
                        "F        (decision) force an unconverged accept: asks to confirm, says why not",
                        "x        (decision) reject: restore the stored calibration: asks to confirm",
                        "s        restart the calibration from the prior: asks to confirm",
                        "space n  (replay) pause / one record forward",
                        "q        quit navtui (navd keeps running)",
                        "",
                        "The wizard follows navd's calibration state by itself.",
                        "Tags: [ok] good  [..] improving  [!!] poor  [--] not excited",
                        "any key closes this help"})
    o.lines.emplace_back(l);
  return o;
}

Overlay confirmation(const Ctx& ctx) {
  const UiState& ui = *ctx.in.ui;
  Overlay o;
  switch (ui.confirm) {
    case Confirm::accept:
      o.title = "Accept the calibration?";
      o.lines = accept_confirmation(ctx, ui);
      break;
    case Confirm::force_accept:
      o.title = "FORCE the accept of an unconverged calibration?";
      o.lines = accept_confirmation(ctx, ui, true);
      break;
    case Confirm::reject:
      o.title = "Reject the calibration?";
      o.lines.emplace_back("Discard the new estimate and restore the stored calibration.");
      o.lines.emplace_back("Nothing is written to the calibration file.");
      break;
    case Confirm::restart:
      o.title = "Restart the calibration?";
      o.lines.emplace_back("Start the DVL calibration again from the prior sigma;");
      o.lines.emplace_back("the estimate gathered so far is dropped (the stored one stays).");
      break;
    case Confirm::none: break;
  }
  o.lines.emplace_back("");
  o.lines.push_back(Line("y", Style::key).add(" send   ").add("n", Style::key).add(" cancel"));
  return o;
}

std::vector<Panel> wizard(const Ctx& ctx, Rect area) {
  const Step step = ctx.in.ui->step;
  const bool wide = area.width >= kWideWidth;
  std::vector<PanelSpec> left, right;
  if (paused(ctx)) left.push_back(pause_panel());
  switch (step) {
    case Step::prechecks:
      left.push_back(instruction_panel(false));
      left.push_back(prechecks_panel());
      (wide ? right : left).push_back(stored_panel(ctx));
      break;
    case Step::manoeuvre:
      left.push_back(instruction_panel(true));
      left.push_back(track_panel());
      if (wide) right.push_back(convergence_panel(1));
      (wide ? right : left).push_back(loops_panel(ctx));
      break;
    case Step::convergence:
      left.push_back(verdict_panel());
      left.push_back(convergence_panel(wide ? 2 : 1));
      break;
    case Step::decision:
      left.push_back(decision_panel(ctx, wide ? area.width / 2 : area.width));
      left.push_back(stored_panel(ctx));
      if (wide) right.push_back(convergence_panel(1));
      (wide ? right : left).push_back(history_panel());
      break;
  }
  if (right.empty()) return stack(ctx, left, area);
  const int lw = area.width / 2;
  std::vector<Panel> out = stack(ctx, left, Rect{area.row, area.col, lw, area.height});
  std::vector<Panel> r = stack(ctx, right, Rect{area.row, area.col + lw, area.width - lw, area.height});
  out.insert(out.end(), r.begin(), r.end());
  return out;
}

std::vector<Panel> overview(const Ctx& ctx, Rect area) {
  if (area.width < kWideWidth) return stack(ctx, overview_panels(ctx, false), area);
  const int lw = area.width / 2;
  std::vector<PanelSpec> specs = overview_panels(ctx, true);
  std::vector<PanelSpec> left{specs[0], specs[2]}, right{specs[1], specs[3]};
  std::vector<Panel> out = stack(ctx, left, Rect{area.row, area.col, lw, area.height});
  std::vector<Panel> r = stack(ctx, right, Rect{area.row, area.col + lw, area.width - lw, area.height});
  out.insert(out.end(), r.begin(), r.end());
  return out;
}


// One-style lines wider than `width` broken at spaces, the continuation indented like the line.
std::vector<Line> wrapped(const std::vector<Line>& lines, int width) {
  std::vector<Line> out;
  for (const Line& l : lines) {
    const std::string text = l.text();
    if (l.spans.size() != 1 || display_width(text) <= width) {
      out.push_back(l);
      continue;
    }
    const std::string indent(text.find_first_not_of(' ') == std::string::npos ? 0 : text.find_first_not_of(' '), ' ');
    const std::vector<std::string> rows = wrap(text.substr(indent.size()), width - static_cast<int>(indent.size()) - 2);
    for (std::size_t i = 0; i < rows.size(); ++i) out.emplace_back((i == 0 ? indent : indent + "  ") + rows[i], l.spans[0].style);
  }
  return out;
}

}  // namespace

Frame build_frame(const ViewInputs& in) {
  static const UiState kDefaultUi;
  static const PlotStore kEmpty;
  ViewInputs fixed_in = in;
  if (!fixed_in.ui) fixed_in.ui = &kDefaultUi;
  if (!fixed_in.store) fixed_in.store = &kEmpty;
  Frame f;
  f.width = in.width;
  f.height = in.height;
  f.utf8 = in.caps.utf8;
  if (in.width < kMinWidth || in.height < kMinHeight) {
    f.too_small = "terminal too small: need " + std::to_string(kMinWidth) + (in.caps.utf8 ? "×" : "x") +
                  std::to_string(kMinHeight) + " (have " + std::to_string(in.width) + (in.caps.utf8 ? "×" : "x") +
                  std::to_string(in.height) + ")";
    return f;
  }
  const Ctx ctx{fixed_in, in.caps.utf8, in.status, fixed_in.store};
  f.header = header(ctx);
  f.keys = keys(ctx);
  const Rect area{1, 0, in.width, in.height - 2};
  f.panels = fixed_in.ui->screen == Screen::overview ? overview(ctx, area) : wizard(ctx, area);
  if (fixed_in.ui->confirm != Confirm::none) f.overlay = confirmation(ctx);
  else if (fixed_in.ui->help) f.overlay = help(ctx);
  if (f.overlay) f.overlay->lines = wrapped(f.overlay->lines, in.width - 4);
  return f;
}

namespace {

struct TextGrid {
  int w, h;
  std::vector<std::vector<std::string>> cells;
  TextGrid(int width, int height)
      : w(width), h(height), cells(static_cast<std::size_t>(height), std::vector<std::string>(static_cast<std::size_t>(width), " ")) {}
  void put(int row, int col, const std::string& glyph) {
    if (row >= 0 && row < h && col >= 0 && col < w) cells[static_cast<std::size_t>(row)][static_cast<std::size_t>(col)] = glyph;
  }
  void text(int row, int col, const std::string& s, int max_cols) {
    int c = 0;
    for (std::size_t i = 0; i < s.size() && c < max_cols;) {
      std::size_t n = 1;
      while (i + n < s.size() && (static_cast<unsigned char>(s[i + n]) & 0xC0) == 0x80) ++n;
      put(row, col + c++, s.substr(i, n));
      i += n;
    }
  }
  void box(int row, int col, int width, int height, const std::string& title, bool utf8) {
    if (width < 2 || height < 2) return;
    const std::string hz = utf8 ? "─" : "-", vt = utf8 ? "│" : "|";
    for (int c = 1; c < width - 1; ++c) {
      put(row, col + c, hz);
      put(row + height - 1, col + c, hz);
    }
    for (int r = 1; r < height - 1; ++r) {
      put(row + r, col, vt);
      put(row + r, col + width - 1, vt);
    }
    put(row, col, utf8 ? "┌" : "+");
    put(row, col + width - 1, utf8 ? "┐" : "+");
    put(row + height - 1, col, utf8 ? "└" : "+");
    put(row + height - 1, col + width - 1, utf8 ? "┘" : "+");
    if (!title.empty()) text(row, col + 2, " " + title + " ", width - 4);
  }
};

}  // namespace

std::vector<std::string> frame_text(const Frame& f) {
  TextGrid g(std::max(0, f.width), std::max(0, f.height));
  if (f.too_small) {
    g.text(0, 0, *f.too_small, f.width);
  } else {
    g.text(0, 0, f.header.text(), f.width);
    for (const Panel& p : f.panels) {
      g.box(p.row, p.col, p.width, p.height, p.title, f.utf8);
      for (std::size_t i = 0; i < p.lines.size() && static_cast<int>(i) < p.height - 2; ++i)
        g.text(p.row + 1 + static_cast<int>(i), p.col + 1, p.lines[i].text(), p.width - 2);
      for (const Plot& plot : p.plots) {
        const CellGrid cells = rasterize(plot, f.utf8);
        for (std::size_t r = 0; r < cells.size(); ++r)
          for (std::size_t c = 0; c < cells[r].size(); ++c)
            if (cells[r][c].glyph != " ") g.put(plot.row + static_cast<int>(r), plot.col + static_cast<int>(c), cells[r][c].glyph);
      }
    }
    if (f.overlay) {
      int w = display_width(f.overlay->title) + 6;
      for (const Line& l : f.overlay->lines) w = std::max(w, display_width(l.text()) + 4);
      w = std::min(w, f.width);
      const int h = std::min(static_cast<int>(f.overlay->lines.size()) + 2, f.height - 2);
      const int row = std::max(1, (f.height - h) / 2), col = std::max(0, (f.width - w) / 2);
      for (int r = 0; r < h; ++r)
        for (int c = 0; c < w; ++c) g.put(row + r, col + c, " ");
      g.box(row, col, w, h, f.overlay->title, f.utf8);
      for (int i = 0; i < h - 2; ++i) g.text(row + 1 + i, col + 2, f.overlay->lines[static_cast<std::size_t>(i)].text(), w - 4);
    }
    g.text(f.height - 1, 0, f.keys.text(), f.width);
  }
  std::vector<std::string> out;
  for (const auto& row : g.cells) {
    std::string line;
    for (const std::string& c : row) line += c;
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out.push_back(line);
  }
  return out;
}

}  // namespace navd::tui
