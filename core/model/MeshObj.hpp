#pragma once

// Wavefront OBJ meshes read without Assimp. Assimp 5.2's OBJ importer leaked on a face naming a
// vertex not declared before it (fuzzing, docs/reliability.md), and it fills a 16 MiB line
// cache for every file, however small (48 MB of memory written per file: about 50 ms per file
// under ASan, most of the mesh fuzzer's time). Only what drawing needs is read:
//   v x y z [w]  or  v x y z r g b   a vertex (divided by w when given; the colour ignored)
//   f a b c ...                        a face; each word "v", "v/vt", "v//vn" or "v/vt/vn", v
//                                      1-based or negative (counted back from the last vertex)
// Faces of 3+ corners become triangles (a quad split at its reflex corner if it has one, as
// Assimp's triangulation does; larger polygons as a fan from their first corner); faces of 1-2
// corners (points, lines), "l", "p", "vt", "vn", groups, smoothing and materials are skipped. A
// line ending in '\' continues on the next; '#' starts a comment.

#include "core/model/Mesh.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <string_view>

namespace payload {

// Appends the vertices used by a face of `text` (times `scale`) and its triangles to `mesh`.
// False with `error` set (naming the line) when a vertex is not 3, 4 or 6 finite numbers or has
// w = 0, a face word does not name a vertex declared before it, or more than `vertexCap`
// vertices are declared; `mesh` is then unchanged.
bool parseObj(std::string_view text, const Eigen::Vector3f& scale, std::size_t vertexCap, TriangleMesh& mesh,
              std::string& error);

// Empty when `text` parses; otherwise why not, e.g.
// "OBJ: line 2: face vertex '1' is not one of the 0 vertices declared before it".
std::string objProblem(const std::string& text);

}  // namespace payload
