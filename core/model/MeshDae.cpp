#include "core/model/MeshDae.hpp"

#include "core/base/Utf8.hpp"

#include <tinyxml.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <set>
#include <string_view>
#include <utility>
#include <vector>

namespace payload {

namespace {

// COLLADA 1.4/1.5 elements whose text is a whitespace-separated list of numbers.
bool holdsNumbers(const char* name) {
  static const char* const kNames[] = {
      "float_array", "int_array", "matrix", "translate", "rotate",           "scale", "lookat", "skew",
      "p",           "v",         "vcount", "h",         "bind_shape_matrix"};
  for (const char* n : kNames)
    if (std::strcmp(name, n) == 0) return true;
  return false;
}

// XML's white space (the S production: space, tab, CR, LF); what Assimp splits number lists on.
// isspace would also split on form feed and vertical tab, where Assimp reads one word.
bool xmlSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

// Empty when every word of `text` is a finite number.
std::string badNumber(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && xmlSpace(text[i])) ++i;
    const std::size_t start = i;
    while (i < text.size() && !xmlSpace(text[i])) ++i;
    if (start == i) break;
    const std::string_view word = text.substr(start, i - start);
    double value = 0.0;
    const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
    if (ec != std::errc() || end != word.data() + word.size() || !std::isfinite(value))
      return std::string(word.substr(0, 40));
  }
  return {};
}

std::size_t countWords(std::string_view text) {
  std::size_t words = 0;
  bool inWord = false;
  for (const char c : text) {
    const bool space = xmlSpace(c);
    if (!space && !inWord) ++words;
    inWord = !space;
  }
  return words;
}

// Empty when every '&' starts one of XML's five entities or a character reference. TinyXML
// drops an unknown one ("&2" reads as "2") where Assimp's own XML reader does not: a number
// list that passes here can still make Assimp allocate gigabytes (found by fuzzing).
std::string badEntity(std::string_view text) {
  static const std::string_view kEntities[] = {"&amp;", "&lt;", "&gt;", "&quot;", "&apos;"};
  for (std::size_t i = text.find('&'); i != std::string_view::npos; i = text.find('&', i + 1)) {
    const std::string_view rest = text.substr(i);
    bool known = false;
    for (const std::string_view e : kEntities) known = known || rest.substr(0, e.size()) == e;
    if (!known && rest.size() > 2 && rest[1] == '#') {
      const bool hex = rest[2] == 'x';
      std::size_t k = hex ? 3 : 2;
      const std::size_t digits = k;
      while (k < rest.size() && (hex ? std::isxdigit(static_cast<unsigned char>(rest[k]))
                                     : std::isdigit(static_cast<unsigned char>(rest[k]))))
        ++k;
      known = k > digits && k < rest.size() && rest[k] == ';';
    }
    if (!known) return std::string(rest.substr(0, 12));
  }
  return {};
}

// Index lists (<p>, <v>, <vcount>, <h>: unsigned; <int_array>: signed) hold whole numbers that
// fit an int. Assimp 5.2 reads them with strtol10, which stops at '.' or 'e' without moving on:
// "3." in a <p> loops for ever and grows a vector until memory runs out (found by fuzzing).
std::string badIndexList(const char* name, std::string_view text) {
  const bool signedValues = std::strcmp(name, "int_array") == 0;
  if (!signedValues && std::strcmp(name, "p") != 0 && std::strcmp(name, "v") != 0 &&
      std::strcmp(name, "vcount") != 0 && std::strcmp(name, "h") != 0)
    return {};
  for (std::size_t i = 0; i < text.size();) {
    while (i < text.size() && xmlSpace(text[i])) ++i;
    const std::size_t start = i;
    while (i < text.size() && !xmlSpace(text[i])) ++i;
    if (start == i) break;
    std::string_view word = text.substr(start, i - start);
    const std::string_view digits = signedValues && word[0] == '-' ? word.substr(1) : word;
    const bool whole =
        !digits.empty() && digits.size() <= 10 &&
        std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }) &&
        std::stoll(std::string(digits)) <= 2147483647;
    if (!whole)
      return std::string("DAE: <") + name + "> holds '" + std::string(word.substr(0, 40)) +
             "', not a whole number of at most 2147483647";
  }
  return {};
}

// A whole number attribute (absent: `absent`); false if present and not digits that fit 32 bits.
bool wholeAttribute(const TiXmlElement* element, const char* name, std::uint64_t absent,
                    std::uint64_t& value) {
  const char* text = element->Attribute(name);
  value = absent;
  if (!text) return true;
  const std::string_view word(text);
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  return ec == std::errc() && end == word.data() + word.size() && !word.empty() && word[0] != '-' &&
         value <= 0xFFFFFFFFu;
}

// A primitive list (<triangles>, <polylist>, <polygons>, <lines>, …) against its indices.
// Assimp 5.2 trusts the sizes in the file before reading: it reserves 3·count·offsets indices
// for <triangles> (2·count·offsets for <lines>), count <vcount> values and Σvcount·offsets
// indices for <polylist>, where offsets = the largest <input offset> + 1 (a count or offset of
// 10⁹: gigabytes, found by fuzzing); and (Debian builds it with asserts) it aborts the process
// when the primitives read differ from count. So: <triangles>, <polylist> one <p> holding
// exactly what count says (none for count 0), <polygons> one <p> per polygon, every <p> a
// multiple of offsets, <lines> no more primitives than its indices hold.
std::string primitiveProblem(const TiXmlElement* element) {
  static const char* const kPrimitives[] = {"triangles",  "polylist", "polygons", "lines",
                                            "linestrips", "trifans",  "tristrips"};
  const char* name = element->Value();
  if (std::none_of(std::begin(kPrimitives), std::end(kPrimitives),
                   [name](const char* p) { return std::strcmp(name, p) == 0; }))
    return {};
  const std::string what = std::string("DAE: <") + name + ">";
  std::uint64_t n = 0;
  if (!wholeAttribute(element, "count", 0, n)) {
    const char* count = element->Attribute("count");
    return what + " count=\"" + std::string(count).substr(0, 20) + "\" is not a whole number";
  }
  const std::string counted = what + " count=\"" + std::to_string(n) + "\"";
  std::uint64_t offsets = 1;
  for (const TiXmlElement* input = element->FirstChildElement("input"); input;
       input = input->NextSiblingElement("input")) {
    std::uint64_t offset = 0;
    if (!wholeAttribute(input, "offset", 0, offset))
      return what + ": an <input> offset is not a whole number";
    offsets = std::max(offsets, offset + 1);
  }
  std::size_t lists = 0, indices = 0;  // <p> elements; words in them
  for (const TiXmlElement* p = element->FirstChildElement("p"); p; p = p->NextSiblingElement("p")) {
    ++lists;
    const std::size_t words = countWords(p->GetText() ? p->GetText() : "");
    if (words % offsets != 0)
      return what + ": a <p> holds " + std::to_string(words) + " indices, not a multiple of the " +
             std::to_string(offsets) + " inputs' offsets";
    indices += words;
  }
  const bool triangles = std::strcmp(name, "triangles") == 0, polylist = std::strcmp(name, "polylist") == 0;
  const bool polygons = std::strcmp(name, "polygons") == 0;
  if (triangles || polylist || polygons) {
    const std::uint64_t needed = polygons ? n : std::min<std::uint64_t>(n, 1);
    if (lists != needed && !(n == 0 && !polygons))
      return counted + " needs " + std::to_string(needed) + " <p>, has " + std::to_string(lists);
  }
  const std::uint64_t vertices = indices / offsets;  // corners the <p> lists hold
  if (triangles && n > 0 && vertices != 3 * n)
    return counted + " needs " + std::to_string(3 * n) + " vertices in <p>, has " + std::to_string(vertices);
  if (std::strcmp(name, "lines") == 0 && n > vertices)
    return counted + " is more lines than its <p> holds (" + std::to_string(vertices) + " vertices)";
  if (polylist && n > 0) {
    const TiXmlElement* vcount = element->FirstChildElement("vcount");
    const char* text = vcount ? vcount->GetText() : nullptr;
    const std::string_view list = text ? text : "";
    if (const std::string bad = badIndexList("vcount", list); !bad.empty()) return bad;
    std::uint64_t values = 0, sum = 0;
    for (std::size_t i = 0; i < list.size();) {
      while (i < list.size() && xmlSpace(list[i])) ++i;
      const std::size_t start = i;
      while (i < list.size() && !xmlSpace(list[i])) ++i;
      if (start == i) break;
      ++values;
      sum += std::stoull(std::string(list.substr(start, i - start)));  // whole numbers: badIndexList
    }
    if (values != n)
      return counted + " needs " + std::to_string(n) + " <vcount> values, has " + std::to_string(values);
    if (sum != vertices)
      return counted + ": <vcount> sums to " + std::to_string(sum) + " vertices, <p> holds " +
             std::to_string(vertices);
  }
  return {};
}

}  // namespace

std::string daeProblem(const std::string& text) {
  // XML 1.0 allows no control character but tab, CR and LF (and no NUL, where TinyXML stops
  // reading and Assimp does not). TinyXML accepts them, and Assimp then reads a number list
  // with a form feed in it as fewer numbers than checked here (a 15-value matrix: leak, fuzzing).
  for (std::size_t i = 0; i < text.size(); ++i)
    if (const auto c = static_cast<unsigned char>(text[i]); c < 0x20 && c != '\t' && c != '\r' && c != '\n') {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", c);
      return std::string("DAE: byte ") + hex + " at offset " + std::to_string(i) + " is not allowed in XML";
    }
  if (const std::size_t at = firstInvalidUtf8(text); at != std::string_view::npos)
    return "DAE: not UTF-8 text (byte " + std::to_string(at) + ")";
  if (const std::string bad = badEntity(text); !bad.empty())
    return "DAE: '" + bad + "…' is not an XML entity (write & as &amp;)";
  TiXmlDocument document;
  document.Parse(text.c_str());
  if (document.Error()) return std::string("DAE: not well-formed XML: ") + document.ErrorDesc();
  const TiXmlElement* root = document.FirstChildElement("COLLADA");
  if (!root) return "DAE: no <COLLADA> element";
  // Depth-first over every element, without recursion: number lists, ids and "#id" references.
  std::set<std::string> ids;
  bool keyedWithoutId = false;  // a <visual_scene> or <library_nodes> <node> without id seen
  std::vector<std::pair<std::string, std::string>> references;  // (element, id referred to)
  for (const TiXmlNode* node = document.FirstChild(); node;) {
    if (const TiXmlElement* element = node->ToElement()) {
      if (const std::string bad =
              badIndexList(element->Value(), element->GetText() ? element->GetText() : "");
          !bad.empty())
        return bad;
      if (holdsNumbers(element->Value())) {
        const char* content = element->GetText();
        if (const std::string bad = badNumber(content ? content : ""); !bad.empty())
          return std::string("DAE: <") + element->Value() + "> holds '" + bad + "', not a finite number";
      }
      // Transform elements have a fixed number of values (Assimp leaks its node tree otherwise).
      static const std::pair<const char*, std::size_t> kArity[] = {
          {"matrix", 16}, {"translate", 3}, {"rotate", 4}, {"scale", 3}, {"lookat", 9}, {"skew", 7}};
      for (const auto& [name, arity] : kArity) {
        if (std::strcmp(element->Value(), name) != 0) continue;
        const char* content = element->GetText();
        if (const std::size_t n = countWords(content ? content : ""); n != arity)
          return std::string("DAE: <") + name + "> needs " + std::to_string(arity) + " numbers, has " +
                 std::to_string(n);
      }
      if (const std::string bad = primitiveProblem(element); !bad.empty()) return bad;
      // An array's count must be there and match its values (Assimp 5.2 dereferences null without it).
      if (std::strcmp(element->Value(), "float_array") == 0 ||
          std::strcmp(element->Value(), "int_array") == 0) {
        const char* count = element->Attribute("count");
        const char* content = element->GetText();
        const std::size_t values = countWords(content ? content : "");
        if (!count || std::to_string(values) != count) {
          return std::string("DAE: <") + element->Value() + "> count=\"" +
                 (count ? std::string(count).substr(0, 20) : "") + "\" does not match its " +
                 std::to_string(values) + " values";
        }
      }
      // Libraries directly in <COLLADA> (the schema's place; Assimp 5.2 reads a nested library
      // twice and leaks the visual scene it enters twice, found by fuzzing).
      if (std::strncmp(element->Value(), "library_", 8) == 0 && node->Parent() != root)
        return std::string("DAE: <") + element->Value() + "> inside <" + node->Parent()->Value() +
               "> (libraries belong directly in <COLLADA>)";
      // Ids are unique in a document (xs:ID). Assimp keys visual scenes and <library_nodes> nodes
      // by id, a missing id as "", and leaks the one a repeated key replaces (fuzzing).
      const char* id = element->Attribute("id");
      if (id && !ids.insert(id).second)
        return "DAE: id '" + std::string(id).substr(0, 40) + "' is defined twice";
      const bool keyedById = std::strcmp(element->Value(), "visual_scene") == 0 ||
                             (std::strcmp(element->Value(), "node") == 0 && node->Parent()->ToElement() &&
                              std::strcmp(node->Parent()->Value(), "library_nodes") == 0);
      if (keyedById && !id && std::exchange(keyedWithoutId, true))
        return std::string("DAE: a second <visual_scene> or <library_nodes> <node> without an id (<") +
               element->Value() + ">)";
      // Every <instance_*> names what it instances (instance_material by target, the rest by url).
      if (std::strncmp(element->Value(), "instance_", 9) == 0) {
        const char* needed = std::strcmp(element->Value(), "instance_material") == 0 ? "target" : "url";
        const char* target = element->Attribute(needed);
        if (!target) return std::string("DAE: <") + element->Value() + "> has no " + needed + " attribute";
        if (target[0] != '#')  // external documents: not supported (Assimp leaks on them)
          return std::string("DAE: <") + element->Value() + "> " + needed + " must be \"#id\" in this file";
      }
      for (const char* attribute : {"url", "source", "target"})
        if (const char* ref = element->Attribute(attribute); ref && ref[0] == '#')
          references.emplace_back(element->Value(), ref + 1);
    }
    if (node->FirstChild()) {
      node = node->FirstChild();
      continue;
    }
    while (node && !node->NextSibling()) node = node->Parent();
    if (node) node = node->NextSibling();
  }
  for (const auto& [element, id] : references)
    if (!ids.count(id))
      return "DAE: <" + element + "> refers to '#" + id.substr(0, 40) + "', which is not defined";
  return {};
}

}  // namespace payload
