#pragma once

// STL meshes read without Assimp (its ASCII STL importer leaks on malformed files; fuzzing,
// docs/reliability.md): binary (80-byte header, uint32 count, 50 bytes per triangle) when the
// size fits that layout, ASCII ("solid … facet normal … outer loop vertex ×3 … endsolid")
// otherwise.

#include "core/model/Mesh.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <string_view>

namespace payload {

// Appends the triangles of `bytes` to `mesh`, three new vertices each (not welded), times
// `scale`. False with `error` set when the bytes are not a well-formed STL, a coordinate is not
// finite, or there are more than `vertexCap` vertices; `mesh` is then unchanged.
bool parseStl(std::string_view bytes, const Eigen::Vector3f& scale, std::size_t vertexCap, TriangleMesh& mesh,
              std::string& error);

}  // namespace payload
