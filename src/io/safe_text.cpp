// Input text made safe to print (safe_text.hpp).
#include "cdpr/io/safe_text.hpp"

#include <cstdint>
#include <cstdio>

namespace cdpr::io {
namespace {

// The code point of the UTF-8 sequence at text[pos] and its length, or length 0 when the bytes
// there are not valid UTF-8 (overlong forms, surrogates and values past U+10FFFF included).
struct CodePoint {
  std::uint32_t value{0};
  std::size_t length{0};
};

CodePoint decode(std::string_view text, std::size_t pos) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[pos + k]); };
  const unsigned char b0 = byte(0);
  if (b0 < 0x80) return {b0, 1};
  std::size_t length = 0;
  std::uint32_t value = 0, min = 0;
  if ((b0 & 0xE0) == 0xC0) {
    length = 2, value = b0 & 0x1Fu, min = 0x80;
  } else if ((b0 & 0xF0) == 0xE0) {
    length = 3, value = b0 & 0x0Fu, min = 0x800;
  } else if ((b0 & 0xF8) == 0xF0) {
    length = 4, value = b0 & 0x07u, min = 0x10000;
  } else {
    return {};
  }
  if (pos + length > text.size()) return {};
  for (std::size_t k = 1; k < length; ++k) {
    if ((byte(k) & 0xC0) != 0x80) return {};
    value = (value << 6) | (byte(k) & 0x3Fu);
  }
  if (value < min || value > 0x10FFFF || (value >= 0xD800 && value <= 0xDFFF)) return {};
  return {value, length};
}

// Code points a terminal may act on: C1 controls (U+0085 NEL, U+009B CSI, ...) and the
// bidirectional embeddings, overrides and isolates, which reorder what is shown.
bool hidden_control(std::uint32_t c) {
  return (c >= 0x80 && c <= 0x9F) || (c >= 0x202A && c <= 0x202E) || (c >= 0x2066 && c <= 0x2069) ||
         c == 0x200E || c == 0x200F;
}

void append_escaped(std::string& out, std::string_view text, std::size_t pos, CodePoint cp) {
  char buffer[16];
  if (cp.length == 0) {
    std::snprintf(buffer, sizeof buffer, "\\x%02x", static_cast<unsigned char>(text[pos]));
    out += buffer;
  } else if (cp.value == '\t') {
    out += "\\t";
  } else if (cp.value == '\n') {
    out += "\\n";
  } else if (cp.value == '\r') {
    out += "\\r";
  } else if (cp.value < 0x20 || cp.value == 0x7F) {
    std::snprintf(buffer, sizeof buffer, "\\x%02x", static_cast<unsigned>(cp.value));
    out += buffer;
  } else if (hidden_control(cp.value)) {
    std::snprintf(buffer, sizeof buffer, "\\u{%04x}", static_cast<unsigned>(cp.value));
    out += buffer;
  } else {
    out.append(text.substr(pos, cp.length));
  }
}

}  // namespace

std::string escape_text(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t pos = 0; pos < text.size();) {
    const CodePoint cp = decode(text, pos);
    append_escaped(out, text, pos, cp);
    pos += cp.length == 0 ? 1 : cp.length;
  }
  return out;
}

std::string excerpt(std::string_view text, std::size_t max_chars) {
  std::string out;
  std::size_t pos = 0;
  for (std::size_t chars = 0; pos < text.size() && chars < max_chars; ++chars) {
    const CodePoint cp = decode(text, pos);
    append_escaped(out, text, pos, cp);
    pos += cp.length == 0 ? 1 : cp.length;
  }
  if (pos < text.size()) out += "... (" + std::to_string(text.size() - pos) + " more bytes)";
  return out;
}

bool has_control_characters(std::string_view text) {
  for (std::size_t pos = 0; pos < text.size();) {
    const CodePoint cp = decode(text, pos);
    if (cp.length == 0) return true;
    const std::uint32_t c = cp.value;
    if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7F || hidden_control(c)) {
      return true;
    }
    pos += cp.length;
  }
  return false;
}

std::string escape_script_text(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t k = 0; k < text.size(); ++k) {
    out += text[k];
    if (text[k] == '<' && k + 1 < text.size() && text[k + 1] == '/') out += '\\';
  }
  return out;
}

std::size_t find_binary(std::string_view text) {
  for (std::size_t pos = 0; pos < text.size();) {
    const CodePoint cp = decode(text, pos);
    if (cp.length == 0 || cp.value == 0) return pos;
    pos += cp.length;
  }
  return std::string_view::npos;
}

std::string_view strip_bom(std::string_view text) {
  return text.substr(0, 3) == "\xEF\xBB\xBF" ? text.substr(3) : text;
}

std::string html_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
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
        out += c;
    }
  }
  return out;
}

}  // namespace cdpr::io
