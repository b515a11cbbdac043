// Strings from claim files are hostile: every place that prints one escapes it for where it
// goes. HTML, SVG and XML (text and attribute values), Markdown (inline text, code spans,
// blocks) and the terminal. What no format may carry raw: C0 control characters other
// than newline and tab, DEL, the C1 controls and the Unicode bidirectional overrides and
// isolates (U+202A ... U+202E, U+2066 ... U+2069), which reorder what a reader sees: each
// is shown as its code, "\x1b" or "\u202e".
#pragma once

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <string>

namespace stabgeom::reports {

// The visible code of a character no output carries raw, or "" when it may stay. `at`
// points into s; `length` receives the bytes it spans.
inline std::string unsafe_code(const std::string& s, std::size_t at, std::size_t& length) {
  const auto b = static_cast<unsigned char>(s[at]);
  char code[16];
  length = 1;
  if ((b < 0x20 && b != '\n' && b != '\t') || b == 0x7f) {
    std::snprintf(code, sizeof code, "\\x%02x", b);
    return code;
  }
  if (b == 0xc2 && at + 1 < s.size()) {  // U+0080 ... U+009F: C1 controls
    const auto c = static_cast<unsigned char>(s[at + 1]);
    if (c >= 0x80 && c <= 0x9f) {
      length = 2;
      std::snprintf(code, sizeof code, "\\u%04x", c);
      return code;
    }
  }
  if (b == 0xe2 && at + 2 < s.size()) {  // U+202A ... U+202E, U+2066 ... U+2069
    const auto c = static_cast<unsigned char>(s[at + 1]), d = static_cast<unsigned char>(s[at + 2]);
    const unsigned cp = 0x2000u + ((c & 0x3fu) << 6) + (d & 0x3fu);
    if ((c & 0xc0) == 0x80 && (d & 0xc0) == 0x80 && ((cp >= 0x202a && cp <= 0x202e) || (cp >= 0x2066 && cp <= 0x2069))) {
      length = 3;
      std::snprintf(code, sizeof code, "\\u%04x", cp);
      return code;
    }
  }
  return {};
}

// Every unsafe character replaced by its code (newlines and tabs kept).
inline std::string visible(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size();) {
    std::size_t n = 1;
    const std::string code = unsafe_code(s, i, n);
    if (code.empty()) out += s[i];
    else out += code;
    i += n;
  }
  return out;
}

// One line: newlines and tabs become spaces, then visible().
inline std::string one_line(const std::string& s) {
  std::string t = s;
  std::replace(t.begin(), t.end(), '\n', ' ');
  std::replace(t.begin(), t.end(), '\r', ' ');
  std::replace(t.begin(), t.end(), '\t', ' ');
  return visible(t);
}

// HTML, SVG and XML text and double-quoted attribute values (the only kind written).
inline std::string escape_markup(const std::string& s) {
  std::string out;
  for (char c : visible(s)) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

// Markdown inline text on one line: no newline (so no line of its own, such as a forged
// verdict), the characters of emphasis, code, links, tables and escapes backslashed, and
// HTML's markup characters escaped.
inline std::string escape_markdown(const std::string& s) {
  std::string out;
  for (char c : one_line(s)) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else if (std::string("\\`*_[]|~").find(c) != std::string::npos) out += std::string("\\") + c;
    else out += c;
  }
  return out;
}

// Markdown paragraphs: each line as escape_markdown, and a line that a block marker would
// start (a heading, a list, a quote, a rule, an ordered item) begins with a backslash.
inline std::string escape_markdown_block(const std::string& s) {
  std::string out, line;
  auto flush = [&] {
    std::string e = escape_markdown(line);
    const std::size_t first = e.find_first_not_of(' ');
    if (first != std::string::npos) {
      const char c = e[first];
      const bool ordered = std::isdigit(static_cast<unsigned char>(c)) != 0;
      if (std::string("#-+>=").find(c) != std::string::npos || ordered) e.insert(first, "\\");
    }
    out += e;
    line.clear();
  };
  for (char c : s) {
    if (c == '\n') flush(), out += '\n';
    else line += c;
  }
  flush();
  return out;
}

// A Markdown code span around `s` (one line): fenced by more backticks than any run in it.
inline std::string markdown_code(const std::string& s) {
  const std::string t = one_line(s);
  std::size_t longest = 0, run = 0;
  for (char c : t) run = c == '`' ? run + 1 : 0, longest = std::max(longest, run);
  const std::string fence(longest + 1, '`');
  const bool pad = !t.empty() && (t.front() == '`' || t.back() == '`');
  return fence + (pad ? " " : "") + t + (pad ? " " : "") + fence;
}

}  // namespace stabgeom::reports
