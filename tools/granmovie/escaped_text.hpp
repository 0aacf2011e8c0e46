#pragma once
// Text quoted for the formats the commands write for other programs: JSON
// strings (compare --json), XML and HTML text and attributes (regress's
// JUnit file and report).

#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

namespace granmovie::tools {

// A JSON string literal, quotes included (RFC 8259: ", \ and control
// characters escaped; other bytes, UTF-8 included, as they are).
inline std::string json_string(std::string_view text) {
  std::string out = "\"";
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out += '\\', out += ch;
    } else if (c < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
      out += buffer;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

// Text for XML or HTML content and double-quoted attributes: & < > " '
// escaped, control characters other than tab and newline (not allowed in
// XML 1.0) replaced by '?'.
inline std::string markup_text(std::string_view text) {
  std::string out;
  for (const char ch : text) {
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default:
        out += (static_cast<unsigned char>(ch) < 0x20 && ch != '\t' && ch != '\n') ? '?' : ch;
    }
  }
  return out;
}

// A number as JSON has it: finite in the shortest form printf's %.17g
// round-trips ("null" for NaN and infinities, which JSON cannot hold).
inline std::string json_number(double v) {
  if (!(v == v) || v - v != 0) return "null";
  char buffer[32];
  for (int digits = 6; digits <= 17; ++digits) {
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
    if (std::strtod(buffer, nullptr) == v) break;
  }
  return buffer;
}

}  // namespace granmovie::tools
