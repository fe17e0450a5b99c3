#pragma once
// Text for SVG and HTML (internal, not installed).

#include <string>
#include <string_view>

namespace footfall::io {

/// `s` with &, <, > and " as XML entities and control characters but
/// newlines as spaces: text for SVG and HTML.
inline std::string markup_escaped(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += (static_cast<unsigned char>(c) < 0x20 && c != '\n') ? ' ' : c;
    }
  }
  return out;
}

}  // namespace footfall::io
