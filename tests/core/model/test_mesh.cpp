// Visual meshes: files through Assimp with scale and visual origin, package:// resolution,
// fixed-joint transforms, fallbacks with warnings, and closed primitive tessellations.
#include "core/model/Mesh.hpp"
#include "core/model/UrdfLoader.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <string>

namespace {

using payload::LinkVisual;
using payload::TriangleMesh;

const std::string kData = std::string(PAYLOAD_SOURCE_DIR) + "/tests/core/data";

// True when every expected point is one of the mesh's vertices (to 1e-6 m) and counts match.
bool sameVertexSet(const TriangleMesh& mesh, const std::vector<Eigen::Vector3d>& expected) {
  if (mesh.vertices.size() != expected.size()) return false;
  for (const auto& p : expected) {
    const bool found = std::any_of(mesh.vertices.begin(), mesh.vertices.end(), [&](const Eigen::Vector3f& v) {
      return (v.cast<double>() - p).norm() < 1e-6;
    });
    if (!found) return false;
  }
  return true;
}

// Signed volume by the divergence theorem (m³); positive for outward-facing triangles.
double signedVolume(const TriangleMesh& mesh) {
  double volume = 0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>(), b = mesh.vertices[t[1]].cast<double>(),
                          c = mesh.vertices[t[2]].cast<double>();
    volume += a.dot(b.cross(c)) / 6.0;
  }
  return volume;
}

// Closed and consistently oriented: each directed edge once, its reverse once.
bool closedManifold(const TriangleMesh& mesh) {
  std::map<std::pair<uint32_t, uint32_t>, int> edges;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++edges[{t[k], t[(k + 1) % 3]}];
  for (const auto& [edge, count] : edges)
    if (count != 1 || edges.count({edge.second, edge.first}) == 0) return false;
  return true;
}

const LinkVisual* visualOf(const std::vector<LinkVisual>& visuals, const std::string& link) {
  for (const auto& v : visuals)
    if (v.link == link) return &v;
  return nullptr;
}

TEST(Mesh, StlWithScaleAndVisualOriginObjThroughPackageAndFixedJoint) {
  const std::string urdf = kData + "/visual_arm.urdf";
  const auto model = payload::loadUrdfFile(urdf);
  ASSERT_EQ(model.dof(), 2);
  std::vector<std::string> warnings;
  const auto visuals = payload::loadVisuals(urdf, model, {kData + "/packages"}, &warnings);
  ASSERT_EQ(visuals.size(), 4u);

  // Tetrahedron corners (0,0,0), e_x, e_y, e_z, scaled (2, 3, 4), turned 90° about z
  // ((x, y) → (−y, x)), moved 0.5 m along x: all in body 0 (= link "arm").
  const LinkVisual* arm = visualOf(visuals, "arm");
  ASSERT_NE(arm, nullptr);
  EXPECT_EQ(arm->body, 0);
  EXPECT_FALSE(arm->mesh.fallback);
  EXPECT_EQ(arm->mesh.triangles.size(), 4u);
  EXPECT_TRUE(sameVertexSet(arm->mesh, {{0.5, 0, 0}, {0.5, 2, 0}, {-2.5, 0, 0}, {0.5, 0, 4}}));

  // Unit cube from the package, scale 0.1, at hand = arm + (1, 0, 0), raised 0.25 m.
  const LinkVisual* hand = visualOf(visuals, "hand");
  ASSERT_NE(hand, nullptr);
  EXPECT_EQ(hand->body, 0);  // merged into arm's body by the fixed joint
  EXPECT_FALSE(hand->mesh.fallback);
  std::vector<Eigen::Vector3d> corners;
  for (int i = 0; i < 8; ++i)
    corners.push_back(Eigen::Vector3d(1.0, 0.0, 0.25) +
                      0.1 * Eigen::Vector3d(i & 1, (i >> 1) & 1, (i >> 2) & 1));
  EXPECT_TRUE(sameVertexSet(hand->mesh, corners));
  EXPECT_EQ(hand->mesh.triangles.size(), 12u);  // six quads triangulated

  // Missing mesh: one warning naming link and file, a fallback box along the link (0 → 0.2 m x).
  const LinkVisual* finger = visualOf(visuals, "finger");
  ASSERT_NE(finger, nullptr);
  EXPECT_EQ(finger->body, 1);
  EXPECT_TRUE(finger->mesh.fallback);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("link 'finger'"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("no_such_mesh.stl"), std::string::npos) << warnings[0];
  float xmin = 1e9f, xmax = -1e9f;
  for (const auto& v : finger->mesh.vertices) {
    xmin = std::min(xmin, v.x());
    xmax = std::max(xmax, v.x());
  }
  EXPECT_NEAR(xmin, 0.0, 1e-6);
  EXPECT_NEAR(xmax, 0.2, 1e-6);

  // Box primitive on the world, 0.2 × 0.2 × 0.1 m centred 0.05 m below the root.
  const LinkVisual* base = visualOf(visuals, "base");
  ASSERT_NE(base, nullptr);
  EXPECT_EQ(base->body, -1);
  EXPECT_NEAR(signedVolume(base->mesh), 0.2 * 0.2 * 0.1, 1e-8);
  for (const auto& v : base->mesh.vertices) EXPECT_NEAR(std::abs(v.z() + 0.05), 0.05, 1e-6);
}

TEST(Mesh, PackageNotOnSearchPathIsAWarningAndFallback) {
  const std::string urdf = kData + "/visual_arm.urdf";
  const auto model = payload::loadUrdfFile(urdf);
  std::vector<std::string> warnings;
  const auto visuals = payload::loadVisuals(urdf, model, {}, &warnings);
  ASSERT_EQ(visuals.size(), 4u);
  EXPECT_TRUE(visualOf(visuals, "hand")->mesh.fallback);
  EXPECT_EQ(warnings.size(), 2u);
}

TEST(Mesh, PackageResolvesAgainstAncestorFolderOfThatName) {
  // tests/core/data/visual_arm.urdf: its folder is named "data".
  const std::string path =
      payload::resolveMeshPath("package://data/meshes/tetra.stl", kData + "/visual_arm.urdf", {});
  EXPECT_EQ(path, kData + "/meshes/tetra.stl");
  EXPECT_EQ(payload::resolveMeshPath("package://nothing/x.stl", kData + "/visual_arm.urdf", {}), "");
}

TEST(Mesh, UnreadableFileAndVertexCapGiveErrorsNotExceptions) {
  std::string error;
  const TriangleMesh garbage =
      payload::readMeshFile(kData + "/meshes/garbage.stl", Eigen::Vector3d::Ones(), &error);
  EXPECT_TRUE(garbage.vertices.empty());
  EXPECT_FALSE(error.empty());
  error.clear();
  const TriangleMesh capped =
      payload::readMeshFile(kData + "/meshes/tetra.stl", Eigen::Vector3d::Ones(), &error, 3);
  EXPECT_TRUE(capped.vertices.empty());
  EXPECT_NE(error.find("cap"), std::string::npos) << error;
}

TEST(Mesh, TwoLinkModelVisualsLoadWithoutWarnings) {
  const std::string urdf = std::string(PAYLOAD_SOURCE_DIR) + "/models/twolink/twolink.urdf";
  const auto model = payload::loadUrdfFile(urdf);
  std::vector<std::string> warnings;
  const auto visuals = payload::loadVisuals(urdf, model, {}, &warnings);
  EXPECT_TRUE(warnings.empty()) << warnings.front();
  ASSERT_EQ(visuals.size(), 4u);
  // Link 1's box spans x = 0 … 1 m of body 0; the tip sphere is centred at x = 1 m of body 1.
  const LinkVisual* link1 = visualOf(visuals, "link1");
  ASSERT_NE(link1, nullptr);
  float xmax = -1e9f;
  for (const auto& v : link1->mesh.vertices) xmax = std::max(xmax, v.x());
  EXPECT_NEAR(xmax, 1.0, 1e-6);
  const LinkVisual* tip = visualOf(visuals, "tip");
  ASSERT_NE(tip, nullptr);
  EXPECT_EQ(tip->body, 1);
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();
  for (const auto& v : tip->mesh.vertices) centre += v;
  centre /= static_cast<float>(tip->mesh.vertices.size());
  EXPECT_LT((centre - Eigen::Vector3f(1, 0, 0)).norm(), 1e-5);
}

TEST(Mesh, PrimitivesAreClosedWithTheVolumeOfTheirPolyhedron) {
  const TriangleMesh box = payload::boxMesh({0.3, 0.2, 0.1});
  EXPECT_TRUE(closedManifold(box));
  EXPECT_NEAR(signedVolume(box), 0.006, 1e-9);
  const int n = 24;
  const TriangleMesh cylinder = payload::cylinderMesh(0.1, 0.5, n);
  EXPECT_TRUE(closedManifold(cylinder));
  // Prism on an inscribed regular n-gon: (n/2) r² sin(2π/n) · h.
  EXPECT_NEAR(signedVolume(cylinder), 0.5 * n * 0.01 * std::sin(2 * std::numbers::pi / n) * 0.5, 1e-7);
  const TriangleMesh sphere = payload::sphereMesh(0.2, 16, 32);
  EXPECT_TRUE(closedManifold(sphere));
  const double exact = 4.0 / 3.0 * std::numbers::pi * 0.008;
  EXPECT_LT(signedVolume(sphere), exact);  // inscribed polyhedron
  EXPECT_GT(signedVolume(sphere), 0.97 * exact);
}

}  // namespace
