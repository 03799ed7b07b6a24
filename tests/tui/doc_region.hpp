// SPDX-License-Identifier: Apache-2.0
// The generated parts of docs/tui.md: text between `<!-- NAME: begin ... -->` and
// `<!-- NAME: end -->` lines, written by the tests that produce it (NAVTUI_UPDATE_DOCS=1) and
// compared by them otherwise; each screen in it is a fenced block under `<!-- capture: ID -->`.
#pragma once
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace navd::tui::test {

struct DocCapture {
  std::string id;       ///< stable, for `<!-- capture: ID -->`
  std::string section;  ///< the "## " heading it goes under
  std::string title;    ///< its "### " heading
  std::string screen;   ///< the rows, each ending in '\n'
};

/// The markdown of `captures` in order: a "## " heading whenever the section changes.
inline std::string captures_markdown(const std::vector<DocCapture>& captures) {
  std::string md, section;
  for (const DocCapture& c : captures) {
    if (c.section != section) {
      section = c.section;
      md += "## " + section + "\n\n";
    }
    md += "<!-- capture: " + c.id + " -->\n### " + c.title + "\n\n```\n" + c.screen + "```\n\n";
  }
  return md;
}

struct DocRegion {
  std::size_t begin = 0, end = 0;  ///< the content: after the begin line, up to the end line
};

/// Where the region `name` is in `doc`; nullopt when either marker is missing.
inline std::optional<DocRegion> find_region(const std::string& doc, const std::string& name) {
  const std::string open = "<!-- " + name + ": begin", close = "<!-- " + name + ": end -->";
  const std::size_t b = doc.find(open);
  if (b == std::string::npos) return std::nullopt;
  const std::size_t content = doc.find('\n', b);
  const std::size_t e = doc.find(close, content == std::string::npos ? b : content);
  if (content == std::string::npos || e == std::string::npos) return std::nullopt;
  return DocRegion{content + 1, e};
}

inline std::optional<std::string> read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The first lines where `want` and `have` differ, as "-have" / "+want" pairs (at most `max`).
inline std::string line_diff(const std::string& have, const std::string& want, int max = 12) {
  auto lines = [](const std::string& t) {
    std::vector<std::string> v;
    std::istringstream in(t);
    for (std::string l; std::getline(in, l);) v.push_back(l);
    return v;
  };
  const auto a = lines(have), b = lines(want);
  std::string out;
  int shown = 0;
  for (std::size_t i = 0; i < std::max(a.size(), b.size()) && shown < max; ++i) {
    const std::string* x = i < a.size() ? &a[i] : nullptr;
    const std::string* y = i < b.size() ? &b[i] : nullptr;
    if (x && y && *x == *y) continue;
    out += "line " + std::to_string(i + 1) + ":\n";
    if (x) out += "- " + *x + "\n";
    if (y) out += "+ " + *y + "\n";
    ++shown;
  }
  return out;
}

/// Compare the region `name` of the doc at `path` with `want`; with NAVTUI_UPDATE_DOCS=1 in
/// the environment write `want` into it instead. "" when in agreement (or updated), else why not.
inline std::string check_or_update_region(const std::string& path, const std::string& name, const std::string& want,
                                          const std::string& how_to_update) {
  const auto doc = read_text(path);
  if (!doc) return "cannot read " + path;
  const auto r = find_region(*doc, name);
  if (!r) return path + " has no \"<!-- " + name + ": begin -->\" ... \"<!-- " + name + ": end -->\" region";
  const std::string have = doc->substr(r->begin, r->end - r->begin);
  if (have == want) return "";
  const char* update = std::getenv("NAVTUI_UPDATE_DOCS");
  if (update && std::string(update) == "1") {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << doc->substr(0, r->begin) << want << doc->substr(r->end);
    return out ? "" : "cannot write " + path;
  }
  return path + " is not what navtui shows; the first differences (- in the doc, + navtui):\n" + line_diff(have, want) +
         "Regenerate: " + how_to_update;
}

}  // namespace navd::tui::test
