#pragma once

// Visual geometry of an arm, for drawing: the URDF <visual> elements loaded (STL and OBJ by
// our own readers, DAE through Assimp; box, cylinder, sphere tessellated) and expressed in
// the frame of the moving body each link was merged into. A mesh that cannot be used is a
// warning and a fallback shape, never an exception.

#include "core/base/InputLimits.hpp"
#include "core/model/RobotModel.hpp"

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace payload {

struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;                // m, body frame of the link's moving body
  std::vector<std::array<std::uint32_t, 3>> triangles;  // indices into vertices
  std::string source;                                   // file path, or "box", "cylinder", "sphere"
  bool fallback = false;                                // true: stands in for a mesh that failed
};

struct LinkVisual {
  int body = -1;     // index into RobotModel::bodies, -1 = world (fixed to the root)
  std::string link;  // the URDF link the visual belongs to
  TriangleMesh mesh;
};

// kMaxMeshVertices (per file; above: warning + fallback) and kMaxMeshBytes: core/base/InputLimits.hpp.

// All visuals of the links of `model`'s chain (and their fixed subtrees). `package://NAME/...`
// resolves against NAME under each packageSearchPath entry, then against the URDF's ancestor
// folders named NAME; relative paths against the URDF's folder. Problems go to `warnings`.
std::vector<LinkVisual> loadVisuals(const std::string& urdfPath, const RobotModel& model,
                                    const std::vector<std::string>& packageSearchPath,
                                    std::vector<std::string>* warnings);

// One mesh file (STL, OBJ or DAE, by its extension) in its own frame, vertices multiplied by
// `scale`. On failure: empty mesh and `error` (if given) says why. A file over kMaxMeshBytes, or
// a binary STL whose header counts more than `vertexCap` vertices, is refused before parsing.
TriangleMesh readMeshFile(const std::string& path, const Eigen::Vector3d& scale, std::string* error,
                          std::size_t vertexCap = kMaxMeshVertices);
// The same from the bytes of a mesh file; `extension` ("stl", "obj", "dae") names the format.
// Files that refer to other files (OBJ materials) load without them.
TriangleMesh readMeshBuffer(const std::string& bytes, const std::string& extension,
                            const Eigen::Vector3d& scale, std::string* error,
                            std::size_t vertexCap = kMaxMeshVertices);

// Closed triangle meshes of primitives, centred at their own origin (cylinder along z).
TriangleMesh boxMesh(const Eigen::Vector3d& size);
TriangleMesh cylinderMesh(double radius, double length, int segments = 24);
TriangleMesh sphereMesh(double radius, int rings = 12, int segments = 24);

// A file path for a URDF mesh reference, or "" if it cannot be found.
std::string resolveMeshPath(const std::string& reference, const std::string& urdfPath,
                            const std::vector<std::string>& packageSearchPath);

}  // namespace payload
