#include "core/model/MeshStl.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace payload {

namespace {

std::string capText(std::size_t vertices, std::size_t cap) {
  return "mesh has " + std::to_string(vertices) + " vertices, above the cap of " + std::to_string(cap);
}

bool parseBinary(std::string_view bytes, const Eigen::Vector3f& scale, std::size_t vertexCap,
                 TriangleMesh& out, std::string& error) {
  std::uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, 4);  // little-endian, as the format says
  if (3ull * count > vertexCap) {
    error = capText(3ull * count, vertexCap) + " (binary STL header)";
    return false;
  }
  TriangleMesh mesh;
  mesh.vertices.reserve(3ull * count);
  for (std::uint32_t t = 0; t < count; ++t) {
    const char* record = bytes.data() + 84 + 50ull * t + 12;  // after the facet normal
    const auto first = static_cast<std::uint32_t>(out.vertices.size() + mesh.vertices.size());
    for (int corner = 0; corner < 3; ++corner) {
      float xyz[3];
      std::memcpy(xyz, record + 12 * corner, sizeof xyz);
      const Eigen::Vector3f v = Eigen::Vector3f(xyz[0], xyz[1], xyz[2]).cwiseProduct(scale);
      if (!v.allFinite()) {
        error = "binary STL: triangle " + std::to_string(t) + " has a non-finite vertex";
        return false;
      }
      mesh.vertices.push_back(v);
    }
    mesh.triangles.push_back({first, first + 1, first + 2});
  }
  out.vertices.insert(out.vertices.end(), mesh.vertices.begin(), mesh.vertices.end());
  out.triangles.insert(out.triangles.end(), mesh.triangles.begin(), mesh.triangles.end());
  return true;
}

// Whitespace-separated words of an ASCII STL.
class Words {
 public:
  explicit Words(std::string_view text) : text_(text) {}
  std::string_view next() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    return text_.substr(start, pos_ - start);
  }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
};

bool number(std::string_view word, float& value) {
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  return ec == std::errc() && end == word.data() + word.size() && std::isfinite(value);
}

bool parseAscii(std::string_view bytes, const Eigen::Vector3f& scale, std::size_t vertexCap,
                TriangleMesh& out, std::string& error) {
  Words words(bytes);
  TriangleMesh mesh;
  std::size_t facet = 0;
  const auto fail = [&](const std::string& what) {
    error = "ASCII STL, facet " + std::to_string(facet) + ": " + what;
    return false;
  };
  const auto expect = [&](std::string_view wanted) {
    const std::string_view got = words.next();
    if (got == wanted) return true;
    return fail("expected '" + std::string(wanted) + "', got '" + std::string(got.substr(0, 40)) + "'");
  };
  if (words.next() != "solid") return fail("does not start with 'solid' (and is not a binary STL)");
  bool nameWords = true;  // after 'solid' and 'endsolid': a name, up to the next keyword
  bool ended = false;
  for (std::string_view word = words.next(); !word.empty(); word = words.next()) {
    if (word == "endsolid" && !ended) {
      nameWords = ended = true;
      continue;
    }
    if (word == "solid" && ended) {
      nameWords = true;
      ended = false;
      continue;
    }
    if (word != "facet") {
      if (nameWords) continue;
      return fail("expected 'facet' or 'endsolid', got '" + std::string(word.substr(0, 40)) + "'");
    }
    if (ended) return fail("a facet after 'endsolid'");
    nameWords = false;
    ++facet;
    float ignored = 0.f;
    if (!expect("normal")) return false;
    for (int k = 0; k < 3; ++k)
      if (!number(words.next(), ignored)) return fail("the normal needs 3 finite numbers");
    if (!expect("outer") || !expect("loop")) return false;
    const auto first = static_cast<std::uint32_t>(out.vertices.size() + mesh.vertices.size());
    std::uint32_t corners = 0;
    for (word = words.next(); word == "vertex"; word = words.next(), ++corners) {
      Eigen::Vector3f v;
      for (int k = 0; k < 3; ++k)
        if (!number(words.next(), v(k))) return fail("a vertex needs 3 finite numbers");
      if (out.vertices.size() + mesh.vertices.size() >= vertexCap) {
        error = "mesh has more vertices than the cap of " + std::to_string(vertexCap);
        return false;
      }
      mesh.vertices.push_back(v.cwiseProduct(scale));
    }
    if (corners < 3) return fail("a facet needs at least 3 vertices, has " + std::to_string(corners));
    for (std::uint32_t k = 1; k + 1 < corners; ++k)  // a polygon: fan of triangles
      mesh.triangles.push_back({first, first + k, first + k + 1});
    if (word != "endloop")
      return fail("expected 'vertex' or 'endloop', got '" + std::string(word.substr(0, 40)) + "'");
    if (!expect("endfacet")) return false;
  }
  out.vertices.insert(out.vertices.end(), mesh.vertices.begin(), mesh.vertices.end());
  out.triangles.insert(out.triangles.end(), mesh.triangles.begin(), mesh.triangles.end());
  return true;
}

}  // namespace

bool parseStl(std::string_view bytes, const Eigen::Vector3f& scale, std::size_t vertexCap, TriangleMesh& mesh,
              std::string& error) {
  if (bytes.size() >= 84) {
    std::uint32_t count = 0;
    std::memcpy(&count, bytes.data() + 80, 4);
    if (bytes.size() == 84 + 50ull * count) return parseBinary(bytes, scale, vertexCap, mesh, error);
  }
  return parseAscii(bytes, scale, vertexCap, mesh, error);
}

}  // namespace payload
