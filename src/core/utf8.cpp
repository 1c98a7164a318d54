#include "core/utf8.hpp"

#include "hstdyn/core/input_error.hpp"

namespace hstdyn {

namespace {

// The length of the well-formed UTF-8 sequence at s[i], 0 if there is none (overlong forms,
// surrogates and code points above U+10FFFF are not).
std::size_t sequence_length(std::string_view s, std::size_t i) {
  const auto byte = [&s](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned c = byte(i);
  std::size_t len = 0;
  unsigned lo = 0x80, hi = 0xbf;  // allowed range of the second byte (RFC 3629, table 3-7)
  if (c < 0x80) {
    return 1;
  } else if (c >= 0xc2 && c <= 0xdf) {
    len = 2;
  } else if (c >= 0xe0 && c <= 0xef) {
    len = 3;
    if (c == 0xe0) lo = 0xa0;
    if (c == 0xed) hi = 0x9f;
  } else if (c >= 0xf0 && c <= 0xf4) {
    len = 4;
    if (c == 0xf0) lo = 0x90;
    if (c == 0xf4) hi = 0x8f;
  } else {
    return 0;
  }
  if (i + len > s.size()) return 0;
  if (byte(i + 1) < lo || byte(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < len; ++k)
    if (byte(i + k) < 0x80 || byte(i + k) > 0xbf) return 0;
  return len;
}

void append_escaped(std::string& out, unsigned char u) {
  static constexpr char hex[] = "0123456789abcdef";
  out += "\\x";
  out += hex[u >> 4];
  out += hex[u & 15];
}

}  // namespace

std::string shown(std::string_view value, std::size_t max_chars) {
  std::string out;
  std::size_t i = 0, chars = 0;
  while (i < value.size() && chars < max_chars) {
    const auto u = static_cast<unsigned char>(value[i]);
    const std::size_t len = sequence_length(value, i);
    if (len == 0 || u < 0x20 || u == 0x7f) {
      append_escaped(out, u);
      ++i;
    } else {
      out.append(value.substr(i, len));
      i += len;
    }
    ++chars;
  }
  if (i < value.size()) out.append("\u2026(").append(std::to_string(value.size())).append(" bytes)");
  return out;
}

namespace text {

std::size_t first_invalid_utf8(std::string_view s) {
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t len = sequence_length(s, i);
    if (len == 0) return i;
    i += len;
  }
  return std::string_view::npos;
}

std::string escape_bytes(std::string_view s) {
  std::string out;
  for (char ch : s) {
    const auto u = static_cast<unsigned char>(ch);
    if (u >= 0x20 && u < 0x7f)
      out += ch;
    else
      append_escaped(out, u);
  }
  return out;
}

}  // namespace text

}  // namespace hstdyn
