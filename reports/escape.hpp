// Text for HTML, SVG and XML: the markup characters escaped.
#pragma once

#include <string>

namespace stabgeom::reports {

inline std::string escape_markup(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

}  // namespace stabgeom::reports
