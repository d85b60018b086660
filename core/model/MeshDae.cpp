#include "core/model/MeshDae.hpp"

#include <tinyxml.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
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
      // A primitive list's count against its <p> elements: Assimp 5.2 (Debian builds it with
      // asserts) aborts the process when they differ (ai_assert in ColladaParser, found by
      // fuzzing). <triangles>, <polylist>: one <p> holding `count` primitives (none for 0);
      // <polygons>: one <p> per polygon.
      if (const char* primitive = element->Value(); std::strcmp(primitive, "triangles") == 0 ||
                                                    std::strcmp(primitive, "polylist") == 0 ||
                                                    std::strcmp(primitive, "polygons") == 0) {
        const char* countText = element->Attribute("count");
        const std::string_view count = countText ? countText : "0";
        std::size_t n = 0;
        const auto [end, ec] = std::from_chars(count.data(), count.data() + count.size(), n);
        if (ec != std::errc() || end != count.data() + count.size() || n > 0xFFFFFFFFu)
          return std::string("DAE: <") + primitive + "> count=\"" + std::string(count.substr(0, 20)) +
                 "\" is not a whole number";
        std::size_t lists = 0;
        for (const TiXmlElement* p = element->FirstChildElement("p"); p; p = p->NextSiblingElement("p"))
          ++lists;
        const bool polygons = std::strcmp(primitive, "polygons") == 0;
        if (const std::size_t needed = polygons ? n : std::min<std::size_t>(n, 1);
            lists != needed && !(n == 0 && !polygons))
          return std::string("DAE: <") + primitive + "> count=\"" + std::string(count.substr(0, 20)) +
                 "\" needs " + std::to_string(needed) + " <p>, has " + std::to_string(lists);
      }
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
