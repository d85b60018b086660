#include "core/model/MeshObj.hpp"

#include <cctype>
#include <charconv>
#include <cstddef>
#include <string_view>

namespace payload {

namespace {

bool space(char c) { return c == ' ' || c == '\t' || c == '\r'; }

}  // namespace

std::string objProblem(const std::string& text) {
  const std::string_view all(text);
  long vertices = 0;  // "v" lines so far
  std::size_t lineNumber = 0;
  for (std::size_t start = 0; start < all.size();) {
    std::size_t end = all.find('\n', start);
    if (end == std::string_view::npos) end = all.size();
    const std::string_view line = all.substr(start, end - start);
    start = end + 1;
    ++lineNumber;
    std::size_t i = 0;
    while (i < line.size() && space(line[i])) ++i;
    const std::string_view rest = line.substr(i);
    const bool vertex = rest.size() >= 2 && rest[0] == 'v' && space(rest[1]);
    const bool face = rest.size() >= 2 && rest[0] == 'f' && space(rest[1]);
    if (vertex) {
      ++vertices;
      continue;
    }
    if (!face) continue;
    // f v1[/vt1[/vn1]] v2... : the first number of each word is the vertex.
    for (std::size_t k = 1; k < rest.size();) {
      while (k < rest.size() && space(rest[k])) ++k;
      const std::size_t wordStart = k;
      while (k < rest.size() && !space(rest[k])) ++k;
      if (wordStart == k) break;
      const std::string_view word = rest.substr(wordStart, k - wordStart);
      long index = 0;
      const auto [stop, ec] = std::from_chars(word.data(), word.data() + word.size(), index);
      const bool numberFirst = ec == std::errc() && (stop == word.data() + word.size() || *stop == '/');
      const long resolved = index < 0 ? vertices + index + 1 : index;
      if (!numberFirst || index == 0 || resolved < 1 || resolved > vertices) {
        return "OBJ: line " + std::to_string(lineNumber) + ": face vertex '" +
               std::string(word.substr(0, 20)) + "' is not one of the " + std::to_string(vertices) +
               " vertices declared before it";
      }
    }
  }
  return {};
}

}  // namespace payload
