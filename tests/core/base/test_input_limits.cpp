// Input caps (core/base/InputLimits.hpp, docs/reliability.md "Limits"): a URDF or project file
// over its size cap, a chain of more than kMaxChainJoints joints, a URDF of more than
// kMaxUrdfLinks links, a mesh over its size or vertex cap are refused with a message naming
// the file and the cap. Oversize files are made sparse in a temporary folder (no disk used).
#include "core/base/InputLimits.hpp"
#include "core/dynamics/ForwardDynamics.hpp"
#include "core/io/Project.hpp"
#include "core/model/Mesh.hpp"
#include "core/model/UrdfLoader.hpp"

#include <Eigen/Core>
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;

class InputLimits : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("payload_limits_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A file of `size` bytes starting with `head`, the rest a hole (sparse, no disk blocks).
  std::string sparseFile(const std::string& name, std::uintmax_t size, const std::string& head = "") const {
    const fs::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << head;
    fs::resize_file(path, size);
    return path.string();
  }
  std::string textFile(const std::string& name, const std::string& text) const {
    const fs::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path.string();
  }

  fs::path dir_;
};

template <class Error, class F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const Error& error) {
    return error.what();
  }
  return "";
}

// "l7" (appended, not "l" + std::to_string: GCC 12 warns -Wrestrict there, a false positive).
std::string named(char prefix, int i) {
  std::string name(1, prefix);
  name += std::to_string(i);
  return name;
}

// A serial chain of `joints` revolute joints about z, each link 1 kg (generated as text).
std::string chainUrdf(int joints) {
  std::string xml = "<robot name=\"chain\">\n<link name=\"l0\"/>\n";
  for (int i = 1; i <= joints; ++i) {
    const std::string link = named('l', i), parent = named('l', i - 1);
    xml +=
        "<link name=\"" + link +
        "\"><inertial><mass value=\"1\"/>"
        "<inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial></link>\n";
    xml += "<joint name=\"" + named('j', i) + "\" type=\"revolute\"><parent link=\"" + parent +
           "\"/><child link=\"" + link +
           "\"/><origin xyz=\"0.1 0 0\"/><axis xyz=\"0 0 1\"/>"
           "<limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"1\"/></joint>\n";
  }
  return xml + "</robot>\n";
}

TEST_F(InputLimits, UrdfFileOverTheSizeCapIsRefusedBeforeReading) {
  const std::string path = sparseFile("huge.urdf", payload::kMaxUrdfBytes + 1, "<robot name=\"x\">");
  const auto start = std::chrono::steady_clock::now();
  const std::string message = errorOf<payload::ModelError>([&] { payload::loadUrdfFile(path); });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find(std::to_string(payload::kMaxUrdfBytes + 1) + " bytes, over the 50 MB cap"),
            std::string::npos)
      << message;
  EXPECT_LT(seconds, 1.0) << "parsed before refusing? (parsing 50 MB takes seconds)";
}

TEST_F(InputLimits, UrdfTextOverTheSizeCapIsRefused) {
  const std::string xml(payload::kMaxUrdfBytes + 1, ' ');
  const std::string message =
      errorOf<payload::ModelError>([&] { payload::loadUrdfString(xml, {}, "big.urdf"); });
  EXPECT_EQ(message.rfind("big.urdf: the URDF is", 0), 0u) << message;
  EXPECT_NE(message.find("over the 50 MB cap"), std::string::npos) << message;
}

TEST_F(InputLimits, ProjectFileOverTheSizeCapIsRefusedBeforeReading) {
  const std::string path = sparseFile("huge.json", payload::kMaxProjectBytes + 1, "{");
  const std::string message = errorOf<payload::ProjectError>([&] { payload::loadProjectFile(path); });
  EXPECT_EQ(message, path + ": the project file is " + std::to_string(payload::kMaxProjectBytes + 1) +
                         " bytes, over the 50 MB cap");
  const std::string text(payload::kMaxProjectBytes + 1, ' ');
  const std::string fromText =
      errorOf<payload::ProjectError>([&] { payload::loadProjectString(text, "", {}, "big.json"); });
  EXPECT_NE(fromText.find("big.json: the project text is"), std::string::npos) << fromText;
}

// The cap is the dynamics' own: a chain at the cap loads and its dynamics evaluate, with the
// exact derivatives (forward dynamics inverts inverse dynamics, and the derivative engine
// is built); one joint more is refused when read.
TEST_F(InputLimits, ChainOverTheJointCapIsRefusedAndOneAtTheCapSolves) {
  const int cap = payload::kMaxChainJoints;
  const payload::RobotModel model = payload::loadUrdfString(chainUrdf(cap), {}, "cap.urdf");
  EXPECT_EQ(model.dof(), cap);
  EXPECT_EQ(model.tipLink, "l" + std::to_string(cap));
  payload::DynamicsWorkspace ws(model);
  const Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(cap, -0.5, 0.5);     // rad
  const Eigen::VectorXd qd = Eigen::VectorXd::LinSpaced(cap, 0.3, -0.2);    // rad/s
  const Eigen::VectorXd qdd = Eigen::VectorXd::LinSpaced(cap, -1.0, 2.0);   // rad/s²
  Eigen::VectorXd tau, back;
  payload::inverseDynamics(ws, q, qd, qdd, 0.5, tau);
  payload::forwardDynamics(ws, q, qd, tau, 0.5, back);
  EXPECT_LT((back - qdd).cwiseAbs().maxCoeff(), 1e-8);
  payload::ForwardDynamicsDerivatives d;
  d.resize(cap);
  payload::forwardDynamicsDerivatives(ws, q, qd, tau, 0.5, d);
  EXPECT_LT((d.qdd - qdd).cwiseAbs().maxCoeff(), 1e-8);

  const std::string over = "l" + std::to_string(cap + 1);
  const std::string message = errorOf<payload::ModelError>(
      [&] { payload::loadUrdfString(chainUrdf(cap + 1), {}, "over.urdf"); });
  EXPECT_EQ(message, "over.urdf: the chain from 'l0' to '" + over + "' has " + std::to_string(cap + 1) +
                         " moving joints, over the cap of " + std::to_string(cap));
  // The same through a file: the message names the path.
  const std::string path = textFile("over.urdf", chainUrdf(cap + 1));
  EXPECT_EQ(errorOf<payload::ModelError>([&] { payload::loadUrdfFile(path); }).rfind(path + ": the chain", 0),
            0u);
}

TEST_F(InputLimits, UrdfWithMoreThanTheLinkCapIsRefused) {
  // Two moving joints, then a fixed side chain of many links: only the link count is over.
  std::string xml = chainUrdf(2);
  xml.resize(xml.size() - std::string("</robot>\n").size());
  const int extra = static_cast<int>(payload::kMaxUrdfLinks);  // 3 + extra links in total
  std::string parent = "l1";
  for (int i = 0; i < extra; ++i) {
    std::string link = "f";
    link += std::to_string(i);
    xml.append("<link name=\"").append(link).append("\"/><joint name=\"j").append(link);
    xml.append("\" type=\"fixed\"><parent link=\"").append(parent).append("\"/><child link=\"");
    xml.append(link).append("\"/></joint>\n");
    parent = link;
  }
  xml += "</robot>\n";
  payload::UrdfOptions options;
  options.tipLink = "l2";
  const std::string message =
      errorOf<payload::ModelError>([&] { payload::loadUrdfString(xml, options, "links.urdf"); });
  EXPECT_EQ(message, "links.urdf: the URDF has " + std::to_string(extra + 3) + " links, over the cap of " +
                         std::to_string(payload::kMaxUrdfLinks));
}

TEST_F(InputLimits, BinaryStlOverTheVertexCapIsRefusedFromItsHeader) {
  // 80-byte header, triangle count, 50 bytes per triangle (zeros): 3·count vertices.
  const std::uint32_t triangles = payload::kMaxMeshVertices / 3 + 1;
  std::string head(80, 'x');
  for (int k = 0; k < 4; ++k) head += static_cast<char>((triangles >> (8 * k)) & 0xff);
  const std::string path = sparseFile("dense.stl", 84 + 50ull * triangles, head);
  std::string error;
  const auto start = std::chrono::steady_clock::now();
  const payload::TriangleMesh mesh = payload::readMeshFile(path, Eigen::Vector3d::Ones(), &error);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_TRUE(mesh.vertices.empty());
  EXPECT_EQ(error, "mesh has " + std::to_string(3ull * triangles) +
                       " vertices, above the cap of 2000000 (binary STL header)");
  EXPECT_LT(seconds, 1.0) << "parsed before refusing? (2M vertices take seconds)";
}

TEST_F(InputLimits, MeshOverTheVertexCapInAUrdfIsAWarningNamingFileAndCap) {
  // An ASCII STL of 4 triangles (12 vertices before welding) against a cap of 11.
  std::string stl = "solid t\n";
  for (int f = 0; f < 4; ++f)
    stl += " facet normal 0 0 1\n  outer loop\n   vertex 0 0 " + std::to_string(f) + "\n   vertex 1 0 " +
           std::to_string(f) + "\n   vertex 0 1 " + std::to_string(f) + "\n  endloop\n endfacet\n";
  stl += "endsolid t\n";
  const std::string path = textFile("four.stl", stl);
  std::string error;
  EXPECT_TRUE(payload::readMeshFile(path, Eigen::Vector3d::Ones(), &error, 11).vertices.empty());
  EXPECT_EQ(error, "mesh has more vertices than the cap of 11");
  error.clear();
  EXPECT_EQ(payload::readMeshFile(path, Eigen::Vector3d::Ones(), &error, 12).vertices.size(), 12u) << error;
}

TEST_F(InputLimits, MeshFileOverTheSizeCapAndUnknownFormatsAreRefused) {
  const std::string big = sparseFile("big.obj", payload::kMaxMeshBytes + 1, "v 0 0 0\n");
  std::string error;
  EXPECT_TRUE(payload::readMeshFile(big, Eigen::Vector3d::Ones(), &error).vertices.empty());
  EXPECT_EQ(error,
            "the mesh file is " + std::to_string(payload::kMaxMeshBytes + 1) + " bytes, over the 200 MB cap");
  error.clear();
  const std::string ply = textFile("t.ply", "ply\nformat ascii 1.0\nend_header\n");
  EXPECT_TRUE(payload::readMeshFile(ply, Eigen::Vector3d::Ones(), &error).vertices.empty());
  EXPECT_EQ(error, "mesh format '.ply' is not STL, OBJ or DAE");
  // Through a URDF: a warning naming the URDF, the link and the mesh file, then a fallback box.
  const std::string urdf = textFile(
      "arm.urdf",
      "<robot name=\"a\"><link name=\"base\"/><link name=\"l1\"><inertial><mass value=\"1\"/>"
      "<inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial>"
      "<visual><geometry><mesh filename=\"big.obj\"/></geometry></visual></link>"
      "<joint name=\"j1\" type=\"continuous\"><parent link=\"base\"/><child link=\"l1\"/></joint></robot>");
  const payload::RobotModel model = payload::loadUrdfFile(urdf);
  std::vector<std::string> warnings;
  const auto visuals = payload::loadVisuals(urdf, model, {}, &warnings);
  ASSERT_EQ(visuals.size(), 1u);
  EXPECT_TRUE(visuals[0].mesh.fallback);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find(urdf + ": link 'l1': mesh '" + big + "': the mesh file is"), std::string::npos)
      << warnings[0];
  EXPECT_NE(warnings[0].find("over the 200 MB cap; drawing a box instead"), std::string::npos) << warnings[0];
}

}  // namespace
