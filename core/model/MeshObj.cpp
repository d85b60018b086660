#include "core/model/MeshObj.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <unordered_map>
#include <vector>

namespace payload {

namespace {

bool space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

// Whitespace-separated words of one line.
class Words {
 public:
  explicit Words(std::string_view line) : line_(line) {}
  std::string_view next() {
    while (pos_ < line_.size() && space(line_[pos_])) ++pos_;
    const std::size_t start = pos_;
    while (pos_ < line_.size() && !space(line_[pos_])) ++pos_;
    return line_.substr(start, pos_ - start);
  }

 private:
  std::string_view line_;
  std::size_t pos_ = 0;
};

bool finiteNumber(std::string_view word, float& value) {
  if (word.size() > 1 && word[0] == '+') word.remove_prefix(1);  // from_chars takes no '+'
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  return ec == std::errc() && end == word.data() + word.size() && std::isfinite(value);
}

// The corner whose interior angle exceeds π (measured against the diagonal to the opposite
// corner), where a concave quad must be split; 0 for a convex quad.
int reflexCorner(const Eigen::Vector3f (&p)[4]) {
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3f& v = p[i];
    const Eigen::Vector3f left = (p[(i + 3) % 4] - v).normalized();
    const Eigen::Vector3f diagonal = (p[(i + 2) % 4] - v).normalized();
    const Eigen::Vector3f right = (p[(i + 1) % 4] - v).normalized();
    const float angle = std::acos(std::clamp(left.dot(diagonal), -1.f, 1.f)) +
                        std::acos(std::clamp(right.dot(diagonal), -1.f, 1.f));  // rad
    if (angle > std::numbers::pi_v<float>) return i;
  }
  return 0;
}

class Reader {
 public:
  Reader(const Eigen::Vector3f& scale, std::size_t vertexCap) : scale_(scale), vertexCap_(vertexCap) {}

  // One logical line (continuations joined); false with error_ set.
  bool line(std::string_view text, std::size_t number) {
    number_ = number;
    if (const auto hash = text.find('#'); hash != std::string_view::npos) text = text.substr(0, hash);
    Words words(text);
    const std::string_view keyword = words.next();
    if (keyword == "v") return vertex(words);
    if (keyword == "f") return face(words);
    return true;  // vt, vn, g, o, s, usemtl, mtllib, l, p, unknown: not needed for drawing
  }

  void finish(TriangleMesh& out) const {
    out.vertices.insert(out.vertices.end(), used_.begin(), used_.end());
    out.triangles.insert(out.triangles.end(), triangles_.begin(), triangles_.end());
  }

  std::string error_;
  std::size_t base_ = 0;  // vertices already in the output mesh

 private:
  bool fail(const std::string& what) {
    error_ = "OBJ: line " + std::to_string(number_) + ": " + what;
    return false;
  }

  bool vertex(Words& words) {
    float values[7];
    int count = 0;
    for (std::string_view word = words.next(); !word.empty(); word = words.next()) {
      if (count == 7 || !finiteNumber(word, values[count]))
        return fail("a vertex needs 3, 4 or 6 finite numbers ('" + std::string(word.substr(0, 20)) + "')");
      ++count;
    }
    if (count != 3 && count != 4 && count != 6)
      return fail("a vertex needs 3, 4 or 6 finite numbers, has " + std::to_string(count));
    Eigen::Vector3f v(values[0], values[1], values[2]);
    if (count == 4) {  // homogeneous coordinates
      if (values[3] == 0.f) return fail("a vertex with w = 0");
      v /= values[3];
      if (!v.allFinite()) return fail("a vertex x/w is not finite");
    }
    if (declared_.size() >= vertexCap_) {
      error_ = "mesh has more vertices than the cap of " + std::to_string(vertexCap_);
      return false;
    }
    v = v.cwiseProduct(scale_);
    if (!v.allFinite()) return fail("a vertex times the scale is not finite");
    declared_.push_back(v);
    return true;
  }

  // The output index of declared vertex `k` (0-based), added on first use.
  std::uint32_t use(std::size_t k) {
    const auto [it, inserted] = index_.try_emplace(k, static_cast<std::uint32_t>(base_ + used_.size()));
    if (inserted) used_.push_back(declared_[k]);
    return it->second;
  }

  bool face(Words& words) {
    std::vector<std::size_t> corners;  // 0-based declared vertices
    for (std::string_view word = words.next(); !word.empty(); word = words.next()) {
      long index = 0;
      const auto [stop, ec] = std::from_chars(word.data(), word.data() + word.size(), index);
      const bool numberFirst = ec == std::errc() && (stop == word.data() + word.size() || *stop == '/');
      const long vertices = static_cast<long>(declared_.size());
      const long resolved = index < 0 ? vertices + index + 1 : index;
      if (!numberFirst || index == 0 || resolved < 1 || resolved > vertices)
        return fail("face vertex '" + std::string(word.substr(0, 20)) + "' is not one of the " +
                    std::to_string(vertices) + " vertices declared before it");
      corners.push_back(static_cast<std::size_t>(resolved - 1));
    }
    if (corners.size() < 3) return true;  // a point or a line: not drawn
    std::size_t first = 0;
    if (corners.size() == 4) {
      const Eigen::Vector3f p[4] = {declared_[corners[0]], declared_[corners[1]], declared_[corners[2]],
                                    declared_[corners[3]]};
      first = static_cast<std::size_t>(reflexCorner(p));
    }
    const std::size_t n = corners.size();
    for (std::size_t k = 1; k + 1 < n; ++k)  // a fan from corner `first`
      triangles_.push_back(
          {use(corners[first]), use(corners[(first + k) % n]), use(corners[(first + k + 1) % n])});
    return true;
  }

  Eigen::Vector3f scale_;
  std::size_t vertexCap_;
  std::size_t number_ = 0;
  std::vector<Eigen::Vector3f> declared_;                 // every "v", scaled
  std::vector<Eigen::Vector3f> used_;                     // those faces use, in order of first use
  std::unordered_map<std::size_t, std::uint32_t> index_;  // declared → output index
  std::vector<std::array<std::uint32_t, 3>> triangles_;
};

}  // namespace

bool parseObj(std::string_view text, const Eigen::Vector3f& scale, std::size_t vertexCap, TriangleMesh& mesh,
              std::string& error) {
  Reader reader(scale, vertexCap);
  reader.base_ = mesh.vertices.size();
  std::string joined;  // a line continued with '\'
  std::size_t joinedStart = 0;
  std::size_t lineNumber = 0;
  for (std::size_t start = 0; start < text.size();) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    start = end + 1;
    ++lineNumber;
    while (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (!line.empty() && line.back() == '\\') {
      if (joined.empty()) joinedStart = lineNumber;
      joined.append(line.substr(0, line.size() - 1)).push_back(' ');
      continue;
    }
    bool ok = true;
    if (!joined.empty()) {
      joined.append(line);
      ok = reader.line(joined, joinedStart);
      joined.clear();
    } else {
      ok = reader.line(line, lineNumber);
    }
    if (!ok) {
      error = reader.error_;
      return false;
    }
  }
  if (!joined.empty() && !reader.line(joined, joinedStart)) {
    error = reader.error_;
    return false;
  }
  reader.finish(mesh);
  return true;
}

std::string objProblem(const std::string& text) {
  TriangleMesh mesh;
  std::string error;
  return parseObj(text, Eigen::Vector3f::Ones(), kMaxMeshVertices, mesh, error) ? std::string() : error;
}

}  // namespace payload
