#pragma once

// Well-formed UTF-8 (RFC 3629: no overlong forms, no surrogates, at most U+10FFFF), checked
// before text reaches a parser that trusts it: TinyXML 2.6.2 takes a lead byte's length on
// trust, so one at the end of a file makes it read past its buffer (fuzzing, finding 17);
// JSON text (a project, a --set value) must be UTF-8.

#include <cctype>
#include <cstddef>
#include <string_view>

namespace payload {

// The offset of the first byte that is not part of well-formed UTF-8, or npos.
inline std::size_t firstInvalidUtf8(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    std::size_t length = 0;
    unsigned char low = 0x80, high = 0xBF;  // allowed range of the second byte
    if (c < 0x80) {
      length = 1;
    } else if (c >= 0xC2 && c <= 0xDF) {
      length = 2;
    } else if (c >= 0xE0 && c <= 0xEF) {
      length = 3;
      if (c == 0xE0) low = 0xA0;
      if (c == 0xED) high = 0x9F;
    } else if (c >= 0xF0 && c <= 0xF4) {
      length = 4;
      if (c == 0xF0) low = 0x90;
      if (c == 0xF4) high = 0x8F;
    } else {
      return i;
    }
    if (i + length > text.size()) return i;
    for (std::size_t k = 1; k < length; ++k) {
      const auto b = static_cast<unsigned char>(text[i + k]);
      if (b < (k == 1 ? low : 0x80) || b > (k == 1 ? high : 0xBF)) return i;
    }
    i += length;
  }
  return std::string_view::npos;
}

// True when the text starts with an XML declaration naming an encoding other than UTF-8
// (e.g. encoding="ISO-8859-1"): such a document is not UTF-8 by right, and TinyXML reads it
// byte by byte (its "legacy" mode) without trusting lead bytes.
inline bool declaresOtherXmlEncoding(std::string_view xml) {
  std::size_t start = xml.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;  // a UTF-8 byte order mark
  if (xml.substr(start, 5) != "<?xml") return false;
  const std::size_t end = xml.find("?>", start);
  const std::string_view declaration = xml.substr(start, end == std::string_view::npos ? 0 : end - start);
  const std::size_t key = declaration.find("encoding");
  if (key == std::string_view::npos) return false;
  const std::size_t quote = declaration.find_first_of("\"'", key);
  if (quote == std::string_view::npos) return false;
  const std::size_t close = declaration.find(declaration[quote], quote + 1);
  if (close == std::string_view::npos) return false;
  std::string_view name = declaration.substr(quote + 1, close - quote - 1);
  auto is = [&](std::string_view expected) {
    if (name.size() != expected.size()) return false;
    for (std::size_t i = 0; i < name.size(); ++i)
      if (std::tolower(static_cast<unsigned char>(name[i])) != expected[i]) return false;
    return true;
  };
  return !is("utf-8") && !is("utf8");
}

}  // namespace payload
