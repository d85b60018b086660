// URDF and mesh inputs that broke a loader (found by fuzzing, tests/fuzz, or while writing the
// fuzz targets), each fed through the same entry the app uses: a clear error or a clean result.
// The raw inputs are also in tests/fuzz/regressions/<target>/ (run by fuzz_corpus_tests); the
// project-file findings are in tests/core/io/test_fuzz_regressions.cpp.
#include "core/model/Mesh.hpp"
#include "core/model/MeshDae.hpp"
#include "core/model/MeshObj.hpp"
#include "core/model/UrdfLoader.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include "tests/support/RegressionInput.hpp"

#include <gtest/gtest.h>
#include <assimp/Importer.hpp>

#include <algorithm>
#include <array>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

// A saved mesh input without its first line (the line that names the format).
std::string withoutFormatLine(const std::string& saved) { return saved.substr(saved.find('\n') + 1); }

// The text of a saved DAE input without its first line, bytes of 0x80 and above as 'x': inputs
// saved before finding 17 hold stray non-UTF-8 bytes, now refused first; the cleaned copy still
// shows the problem each was saved for.
std::string asciiDae(const std::string& saved) {
  std::string text = withoutFormatLine(saved);
  std::replace_if(
      text.begin(), text.end(), [](char c) { return static_cast<unsigned char>(c) >= 0x80; }, 'x');
  return text;
}

// The message readMeshBuffer gives for text it must refuse (and it returns no mesh).
std::string meshRefusal(const std::string& text, const char* format) {
  std::string error;
  EXPECT_TRUE(payload::readMeshBuffer(text, format, Eigen::Vector3d::Ones(), &error).vertices.empty())
      << format;
  return error;
}

// A DAE input saved before finding 17: refused whole as non-UTF-8 at `byte` (refused first
// since finding 17), and its ASCII copy by the check the input was saved for.
void expectSavedDaeRefusals(const char* file, int byte, const std::string& asciiProblem) {
  SCOPED_TRACE(file);
  const std::string saved = payload::testing::regressionInput(file);
  EXPECT_EQ(meshRefusal(withoutFormatLine(saved), "dae"), "DAE: not UTF-8 text (byte " + std::to_string(byte) + ")");
  EXPECT_EQ(payload::daeProblem(asciiDae(saved)), asciiProblem);
}

std::string urdfError(const std::string& xml) {
  try {
    (void)payload::loadUrdfString(xml, {}, "loop.urdf");
  } catch (const payload::ModelError& error) {
    return error.what();
  }
  return "";
}

const char* kInertial =
    "<inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" "
    "izz=\"1\"/></inertial>";

// fuzz_urdf (leak): a joint whose parent and child are the same link. urdfdom keeps child
// links by shared_ptr, so the loop leaked the whole model (LeakSanitizer), and a walk from that
// link to the root would never end. Now: one ModelError, and the loop is cut before release.
TEST(FuzzRegression, JointLoopIsAnErrorNotALeakOrAHang) {
  const std::string selfLoop = std::string("<robot name=\"r\"><link name=\"base\"/><link name=\"a\">") +
                               kInertial +
                               "</link><joint name=\"j1\" type=\"continuous\"><parent link=\"base\"/><child "
                               "link=\"a\"/></joint><link name=\"b\">" +
                               kInertial +
                               "</link><joint name=\"j2\" type=\"continuous\"><parent link=\"b\"/><child "
                               "link=\"b\"/></joint></robot>";
  EXPECT_NE(urdfError(selfLoop).find("loop.urdf: link 'b' is its own ancestor"), std::string::npos)
      << urdfError(selfLoop);
  // Two links each the other's parent, beside a proper root and chain.
  const std::string twoCycle = std::string("<robot name=\"r\"><link name=\"base\"/><link name=\"a\">") +
                               kInertial +
                               "</link><joint name=\"j1\" type=\"continuous\"><parent link=\"base\"/><child "
                               "link=\"a\"/></joint><link name=\"b\">" +
                               kInertial + "</link><link name=\"c\">" + kInertial +
                               "</link><joint name=\"j2\" type=\"continuous\"><parent link=\"b\"/><child "
                               "link=\"c\"/></joint><joint name=\"j3\" type=\"continuous\"><parent "
                               "link=\"c\"/><child link=\"b\"/></joint></robot>";
  const std::string message = urdfError(twoCycle);
  EXPECT_NE(message.find("is its own ancestor"), std::string::npos) << message;
  EXPECT_NE(message.find("closes a loop; a URDF must be a tree"), std::string::npos) << message;
  // The input the fuzzer saved (the PUMA 560 with joint2's child set to its parent link1).
  EXPECT_NE(urdfError(payload::testing::regressionInput("urdf/leak-self-loop-joint.urdf"))
                .find("link 'link1' is the child of two joints ('joint1' and 'joint2')"),
            std::string::npos);
}

// Found by fuzz_mesh in a DAE (finding 17), the same TinyXML reads URDF text: a UTF-8 lead
// byte at the end makes it read past its buffer. A URDF must be UTF-8 unless its XML
// declaration names another encoding (read byte by byte, as before).
TEST(FuzzRegression, UrdfThatIsNotUtf8IsRefusedUnlessItDeclaresAnEncoding) {
  const std::string arm = std::string("<robot name=\"r\"><link name=\"base\"/><link name=\"a\">") +
                          kInertial +
                          "</link><joint name=\"j1\" type=\"continuous\"><parent link=\"base\"/><child "
                          "link=\"a\"/></joint></robot>";
  ASSERT_EQ(urdfError(arm), "");
  EXPECT_EQ(urdfError(arm + "\xC3"), "loop.urdf: the URDF is not UTF-8 text (byte " +
                                         std::to_string(arm.size()) + ") and declares no other encoding");
  // Latin-1 'ö' in a comment: refused without a declaration, read with one.
  const std::string latin1 =
      "<!-- Gr\xF6\xDF"
      "e -->" +
      arm;
  EXPECT_NE(urdfError(latin1).find("is not UTF-8 text (byte 7)"), std::string::npos) << urdfError(latin1);
  EXPECT_EQ(urdfError("<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>" + latin1), "");
  EXPECT_NE(urdfError("<?xml version=\"1.0\" encoding=\"UTF-8\"?>" + latin1).find("is not UTF-8 text"),
            std::string::npos);
  // Proper UTF-8 ('ö' as C3 B6) is read.
  EXPECT_EQ(urdfError("<!-- Gr\xC3\xB6\xC3\x9F"
                      "e -->" +
                      arm),
            "");
}

// fuzz_mesh (leak): Assimp 5.2's ASCII STL importer leaks its half-built mesh when a facet is
// malformed (a line "v3" among the vertices). STL is now read by core/model/MeshStl: an error
// naming the facet, nothing leaked.
TEST(FuzzRegression, MalformedAsciiStlIsAnErrorWithoutAssimp) {
  const std::string saved = payload::testing::regressionInput("mesh/leak-assimp-ascii-stl.stl.txt");
  const std::string stl = withoutFormatLine(saved);
  std::string error;
  const payload::TriangleMesh mesh = payload::readMeshBuffer(stl, "stl", Eigen::Vector3d::Ones(), &error);
  EXPECT_TRUE(mesh.vertices.empty());
  EXPECT_EQ(error, "ASCII STL, facet 7: a facet needs at least 3 vertices, has 2");
  // Well-formed ASCII and binary STL of the same tetrahedron give the same welded mesh.
  std::string ascii = "solid t\n";
  const float corners[4][3][3] = {{{0, 0, 0}, {0, 1, 0}, {1, 0, 0}},
                                  {{0, 0, 0}, {1, 0, 0}, {0, 0, 1}},
                                  {{0, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                                  {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  std::string binary(80, ' ');
  const std::uint32_t count = 4;
  binary.append(reinterpret_cast<const char*>(&count), 4);
  for (const auto& facet : corners) {
    ascii += "facet normal 0 0 0 outer loop\n";
    binary.append(12, '\0');
    for (const auto& v : facet) {
      ascii +=
          "vertex " + std::to_string(v[0]) + " " + std::to_string(v[1]) + " " + std::to_string(v[2]) + "\n";
      binary.append(reinterpret_cast<const char*>(v), 12);
    }
    ascii += "endloop endfacet\n";
    binary.append(2, '\0');
  }
  ascii += "endsolid t\n";
  error.clear();
  const payload::TriangleMesh a = payload::readMeshBuffer(ascii, "stl", Eigen::Vector3d(2, 2, 2), &error);
  EXPECT_EQ(error, "");
  const payload::TriangleMesh b = payload::readMeshBuffer(binary, "STL", Eigen::Vector3d(2, 2, 2), &error);
  EXPECT_EQ(error, "");
  ASSERT_EQ(a.vertices.size(), 4u);  // 12 corners welded into the 4 points
  ASSERT_EQ(b.vertices.size(), 4u);
  EXPECT_EQ(a.triangles.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_TRUE(a.vertices[i].isApprox(b.vertices[i])) << i;
  EXPECT_FLOAT_EQ(a.vertices[1].maxCoeff() + a.vertices[2].maxCoeff() + a.vertices[3].maxCoeff(), 6.0f);
  // Non-finite coordinates and a truncated facet are errors, not meshes.
  EXPECT_EQ(meshRefusal("solid x facet normal 0 0 1 outer loop vertex nan 0 0", "stl"),
            "ASCII STL, facet 1: a vertex needs 3 finite numbers");
  EXPECT_EQ(meshRefusal("solid x facet normal 0 0 1 outer loop vertex 0 0 0", "stl"),
            "ASCII STL, facet 1: a facet needs at least 3 vertices, has 1");
}

// fuzz_mesh (leak): Assimp 5.2's Collada importer leaks its node tree when a number list does
// not parse (<matrix>1 0vertex 0 1 …</matrix>). Such files are refused before Assimp runs.
TEST(FuzzRegression, DaeWithBadNumberListIsRefusedBeforeAssimp) {
  const std::string saved = payload::testing::regressionInput("mesh/leak-assimp-dae-bad-matrix.dae.txt");
  const std::string dae = withoutFormatLine(saved);
  std::string error;
  EXPECT_EQ(meshRefusal(dae, "dae"), "DAE: <matrix> holds '0vertex', not a finite number");
  // The corpus tetrahedron it came from (the matrix moves it 0.5 m along x) still loads.
  const std::string good = payload::testing::regressionInput("../corpus/mesh/tetra.dae.txt");
  error.clear();
  const payload::TriangleMesh mesh =
      payload::readMeshBuffer(withoutFormatLine(good), "dae", Eigen::Vector3d::Ones(), &error);
  EXPECT_EQ(error, "");
  ASSERT_EQ(mesh.vertices.size(), 4u);
  float minX = 1e9f;
  for (const auto& v : mesh.vertices) minX = std::min(minX, v.x());
  EXPECT_FLOAT_EQ(minX, 0.5f);
  EXPECT_EQ(payload::readMeshBuffer("<COLLADA><float_array>1 nan</float_array></COLLADA>", "dae",
                                    Eigen::Vector3d::Ones(), &error)
                .vertices.size(),
            0u);
  EXPECT_EQ(error, "DAE: <float_array> holds 'nan', not a finite number");
  // A second leak of the same importer: the scene instanced by the file is not defined.
  const std::string unresolved =
      payload::testing::regressionInput("mesh/leak-assimp-dae-unresolved-scene.dae.txt");
  EXPECT_EQ(meshRefusal(withoutFormatLine(unresolved), "dae"),
            "DAE: <instance_visual_scene> refers to '#scene', which is not defined");
  // A third: the scene's instance has no url at all.
  expectSavedDaeRefusals("mesh/leak-assimp-dae-instance-without-url.dae.txt", 1235,
                         "DAE: <instance_visual_scene> has no url attribute");
  // fuzz_mesh (crash, SEGV in Assimp): a <float_array> without its count attribute.
  const std::string noCount =
      payload::testing::regressionInput("mesh/crash-assimp-dae-float-array-without-count.dae.txt");
  // Its stray bytes 0x01 0x03 are refused first since finding 15; without them, the count rule.
  EXPECT_EQ(meshRefusal(withoutFormatLine(noCount), "dae"),
            "DAE: byte 0x01 at offset 774 is not allowed in XML");
  std::string cleaned = asciiDae(noCount);
  std::replace_if(
      cleaned.begin(), cleaned.end(), [](char c) { return c == '\x01' || c == '\x03'; }, ' ');
  EXPECT_EQ(payload::daeProblem(cleaned), "DAE: <float_array> count=\"\" does not match its 12 values");
  EXPECT_EQ(meshRefusal("<COLLADA><float_array count=\"3\">1 2</float_array></COLLADA>", "dae"),
            "DAE: <float_array> count=\"3\" does not match its 2 values");
  // fuzz_mesh (leaks): a 15-value <matrix>; an instance url not of the form "#id".
  const std::string shortMatrix =
      payload::testing::regressionInput("mesh/leak-assimp-dae-matrix-15-values.dae.txt");
  EXPECT_EQ(meshRefusal(withoutFormatLine(shortMatrix), "dae"), "DAE: <matrix> needs 16 numbers, has 15");
  expectSavedDaeRefusals("mesh/leak-assimp-dae-url-not-local.dae.txt", 119,
                         "DAE: <instance_visual_scene> url must be \"#id\" in this file");
  EXPECT_TRUE(
      payload::readMeshBuffer("<COLLADA><node>", "dae", Eigen::Vector3d::Ones(), &error).vertices.empty());
  EXPECT_EQ(error.rfind("DAE: not well-formed XML", 0), 0u) << error;
}

// fuzz_mesh (out of memory: 12 GB and 110 s for a 1.3 KB file): "&2" in a <p> index list.
// TinyXML drops the unknown entity (the list reads "… 3 2 1 …") where Assimp's XML reader does
// not, and Assimp then sizes its index buffers from garbage. An '&' that is not an XML entity
// is refused before either parser runs.
TEST(FuzzRegression, DaeWithAnUnknownEntityIsRefusedBeforeAssimp) {
  const std::string saved =
      payload::testing::regressionInput("mesh/oom-assimp-dae-unknown-entity-in-p.dae.txt");
  EXPECT_EQ(meshRefusal(withoutFormatLine(saved), "dae"),
            "DAE: '&2 1 2 3</p>…' is not an XML entity (write & as &amp;)");
  // The five entities and character references are still fine.
  EXPECT_EQ(payload::daeProblem("<COLLADA><asset><title>a &amp; b &lt;c&gt; &quot;&apos; &#65;&#x42;</title>"
                                "</asset></COLLADA>"),
            "");
  EXPECT_NE(payload::daeProblem("<COLLADA><asset><title>&#;</title></asset></COLLADA>"), "");
  EXPECT_NE(payload::daeProblem("<COLLADA><asset><title>&#12</title></asset></COLLADA>"), "");
}

// fuzz_mesh (leak): an OBJ face that refers to a vertex not declared before it ("f 1 6 2" as
// the first lines). Assimp 5.2 throws "vertex index out of range" and leaks what it had
// built. Every face index is checked against the vertices declared so far, before Assimp.
TEST(FuzzRegression, ObjFaceBeforeItsVerticesIsRefusedBeforeAssimp) {
  const std::string saved =
      payload::testing::regressionInput("mesh/leak-assimp-obj-face-before-vertices.obj.txt");
  std::string error;
  EXPECT_EQ(meshRefusal(withoutFormatLine(saved), "obj"),
            "OBJ: line 2: face vertex '1' is not one of the 0 vertices declared before it");
  // Indices 1-based, negative counted back, with texture and normal parts: a good quad loads.
  const std::string quad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 -2//1 -1//1\n";
  EXPECT_EQ(payload::objProblem(quad), "");
  error.clear();
  EXPECT_EQ(payload::readMeshBuffer(quad, "obj", Eigen::Vector3d::Ones(), &error).vertices.size(), 4u)
      << error;
  EXPECT_NE(payload::objProblem("v 0 0 0\nf 1 0 1\n"), "");   // 0 is no index
  EXPECT_NE(payload::objProblem("v 0 0 0\nf 1 -2 1\n"), "");  // before the first vertex
  EXPECT_NE(payload::objProblem("v 0 0 0\nf 1 x 1\n"), "");   // not a number
}

// fuzz_mesh (leak, finding 13): a <library_visual_scenes> inside a <visual_scene>. Assimp 5.2
// keeps visual scenes and the nodes of <library_nodes> as owned pointers in one map keyed by id
// (a missing id as ""), reads a nested library twice, and leaks the scene a repeated key
// replaces; the same leak comes from a repeated id or two id-less scenes (each checked under
// LeakSanitizer with fuzz_mesh before this check). Libraries must sit directly in <COLLADA>,
// ids are unique (xs:ID) and at most one such element may lack an id.
TEST(FuzzRegression, DaeVisualSceneEnteredTwiceIsRefusedBeforeAssimp) {
  const std::string saved =
      payload::testing::regressionInput("mesh/leak-assimp-dae-library-inside-visual-scene.dae.txt");
  EXPECT_EQ(meshRefusal(withoutFormatLine(saved), "dae"),
            "DAE: <library_visual_scenes> inside <visual_scene> (libraries belong directly in <COLLADA>)");
  const std::string scene = "<scene><instance_visual_scene url=\"#scene\"/></scene></COLLADA>";
  EXPECT_EQ(payload::daeProblem("<COLLADA><library_visual_scenes><visual_scene id=\"scene\"/>"
                                "<visual_scene id=\"scene\"/></library_visual_scenes>" +
                                scene),
            "DAE: id 'scene' is defined twice");
  EXPECT_EQ(payload::daeProblem("<COLLADA><library_visual_scenes><visual_scene id=\"scene\"/>"
                                "</library_visual_scenes><library_visual_scenes><visual_scene id=\"scene\"/>"
                                "</library_visual_scenes>" +
                                scene),
            "DAE: id 'scene' is defined twice");
  EXPECT_EQ(
      payload::daeProblem("<COLLADA><library_nodes><node id=\"n\"/><node id=\"n\"/></library_nodes>"
                          "<library_visual_scenes><visual_scene id=\"scene\"/></library_visual_scenes>" +
                          scene),
      "DAE: id 'n' is defined twice");
  EXPECT_EQ(payload::daeProblem("<COLLADA><library_visual_scenes><visual_scene/><visual_scene/>"
                                "<visual_scene id=\"scene\"/></library_visual_scenes>" +
                                scene),
            "DAE: a second <visual_scene> or <library_nodes> <node> without an id (<visual_scene>)");
  // Still fine: one id-less scene, nodes without ids inside a scene, distinct ids.
  EXPECT_EQ(
      payload::daeProblem("<COLLADA><library_nodes><node id=\"n\"/><node id=\"k\"/></library_nodes>"
                          "<library_visual_scenes><visual_scene/><visual_scene id=\"scene\"><node/><node/>"
                          "</visual_scene></library_visual_scenes>" +
                          scene),
      "");
}

// fuzz_mesh (crash, finding 14): <triangles count="4"> without a <p>. Debian builds Assimp 5.2
// with asserts, and its Collada parser asserts that the primitives read equal `count`: the
// process aborts (the app would die). Each case below aborted in Assimp before this check (run
// on Assimp directly); the three accepted ones load.
TEST(FuzzRegression, DaePrimitiveCountNotMatchingItsListsIsRefusedBeforeAssimp) {
  const std::string saved =
      payload::testing::regressionInput("mesh/crash-assimp-dae-triangles-count-without-p.dae.txt");
  std::string error;
  EXPECT_EQ(meshRefusal(withoutFormatLine(saved), "dae"), "DAE: <triangles> count=\"4\" needs 1 <p>, has 0");
  const std::string head =
      "<COLLADA><library_geometries><geometry id=\"g\"><mesh><source id=\"s\"><float_array id=\"a\" "
      "count=\"9\">0 0 0 1 0 0 0 1 0</float_array><technique_common><accessor source=\"#a\" count=\"3\" "
      "stride=\"3\"><param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/><param name=\"Z\" "
      "type=\"float\"/></accessor></technique_common></source><vertices id=\"v\"><input "
      "semantic=\"POSITION\" "
      "source=\"#s\"/></vertices>";
  const std::string tail =
      "</mesh></geometry></library_geometries><library_visual_scenes><visual_scene id=\"scene\"><node "
      "id=\"n\"><instance_geometry url=\"#g\"/></node></visual_scene></library_visual_scenes><scene>"
      "<instance_visual_scene url=\"#scene\"/></scene></COLLADA>";
  const std::string input = "<input semantic=\"VERTEX\" source=\"#v\" offset=\"0\"/>";
  const auto dae = [&](const std::string& primitives) { return head + primitives + tail; };
  EXPECT_EQ(
      payload::daeProblem(dae("<triangles count=\"1\">" + input + "<p>0 1 2</p><p>0 1 2</p></triangles>")),
      "DAE: <triangles> count=\"1\" needs 1 <p>, has 2");
  EXPECT_EQ(payload::daeProblem(dae("<polygons count=\"2\">" + input + "<p>0 1 2</p></polygons>")),
            "DAE: <polygons> count=\"2\" needs 2 <p>, has 1");
  EXPECT_EQ(payload::daeProblem(dae("<polygons count=\"0\">" + input + "<p>0 1 2</p></polygons>")),
            "DAE: <polygons> count=\"0\" needs 0 <p>, has 1");
  EXPECT_EQ(payload::daeProblem(dae("<polylist count=\"1\">" + input + "<vcount>3</vcount></polylist>")),
            "DAE: <polylist> count=\"1\" needs 1 <p>, has 0");
  EXPECT_EQ(payload::daeProblem(dae("<triangles count=\"-1\">" + input + "<p>0 1 2</p></triangles>")),
            "DAE: <triangles> count=\"-1\" is not a whole number");
  for (const std::string& good : {"<triangles count=\"1\">" + input + "<p>0 1 2</p></triangles>",
                                  "<polygons count=\"1\">" + input + "<p>0 1 2</p></polygons>",
                                  "<triangles count=\"0\">" + input + "<p>0 1 2</p></triangles>"})
    EXPECT_EQ(payload::daeProblem(dae(good)), "") << good;
  error.clear();
  EXPECT_EQ(payload::readMeshBuffer(dae("<triangles count=\"1\">" + input + "<p>0 1 2</p></triangles>"),
                                    "dae", Eigen::Vector3d::Ones(), &error)
                .triangles.size(),
            1u)
      << error;
}

// fuzz_mesh (leak, finding 15): a form feed (0x0C) between two numbers of a <matrix>. Our
// check split the list on it (16 numbers), Assimp 5.2 does not (15: it leaks its node tree,
// as in finding 9). XML 1.0 allows no control character but tab, CR and LF: such bytes (and
// NUL, where TinyXML stops reading and Assimp goes on) are refused, and number lists are split
// on XML's white space only.
TEST(FuzzRegression, DaeWithAControlCharacterIsRefusedBeforeAssimp) {
  const std::string saved =
      payload::testing::regressionInput("mesh/leak-assimp-dae-form-feed-in-matrix.dae.txt");
  const std::string dae = withoutFormatLine(saved);
  ASSERT_EQ(dae.find('\f'), 81u);
  std::string error;
  EXPECT_EQ(meshRefusal(dae, "dae"), "DAE: byte 0x0C at offset 81 is not allowed in XML");
  EXPECT_EQ(payload::daeProblem(std::string("<COLLADA>\0<x/></COLLADA>", 23)),
            "DAE: byte 0x00 at offset 9 is not allowed in XML");
  EXPECT_EQ(payload::daeProblem("<COLLADA><asset><title>\va</title></asset></COLLADA>"),
            "DAE: byte 0x0B at offset 23 is not allowed in XML");
  // Tab, CR and LF separate numbers as before.
  EXPECT_EQ(
      payload::daeProblem("<COLLADA><library_visual_scenes><visual_scene id=\"s\"><node><matrix>1\t0 0 0\r\n"
                          "0 1 0 0 0 0 1 0 0 0 0 1</matrix></node></visual_scene></library_visual_scenes>"
                          "</COLLADA>"),
      "");
}

// fuzz_mesh (out of memory, finding 16): "3." in a <p>. Assimp 5.2 reads index lists with
// strtol10, which stops at the '.' without moving on: it loops for ever, growing a vector (3 GB
// in a second). Sizes Assimp trusts before reading did the same (each variant below ran out of
// memory under fuzz_mesh before this check): "1e0" in a <p>, a <triangles>, <polylist> or <lines>
// count of 10⁹, a <vcount> summing to 10⁹, an <input> offset of 10⁹.
TEST(FuzzRegression, DaeIndexListsAndSizesAreCheckedBeforeAssimp) {
  expectSavedDaeRefusals("mesh/oom-assimp-dae-dot-in-index-list.dae.txt", 93,
                         "DAE: <p> holds '3.', not a whole number of at most 2147483647");
  const std::string head =
      "<COLLADA><library_geometries><geometry id=\"g\"><mesh><source id=\"s\"><float_array id=\"a\" "
      "count=\"9\">0 0 0 1 0 0 0 1 0</float_array><technique_common><accessor source=\"#a\" count=\"3\" "
      "stride=\"3\"/></technique_common></source><vertices id=\"v\"><input semantic=\"POSITION\" "
      "source=\"#s\"/></vertices>";
  const std::string tail =
      "</mesh></geometry></library_geometries><library_visual_scenes><visual_scene id=\"scene\"><node "
      "id=\"n\"><instance_geometry url=\"#g\"/></node></visual_scene></library_visual_scenes><scene>"
      "<instance_visual_scene url=\"#scene\"/></scene></COLLADA>";
  const std::string input = "<input semantic=\"VERTEX\" source=\"#v\" offset=\"0\"/>";
  const auto dae = [&](const std::string& primitives) {
    return payload::daeProblem(head + primitives + tail);
  };
  EXPECT_EQ(dae("<triangles count=\"1\">" + input + "<p>0 1e0 2</p></triangles>"),
            "DAE: <p> holds '1e0', not a whole number of at most 2147483647");
  EXPECT_EQ(dae("<triangles count=\"1000000000\">" + input + "<p>0 1 2</p></triangles>"),
            "DAE: <triangles> count=\"1000000000\" needs 3000000000 vertices in <p>, has 3");
  EXPECT_EQ(dae("<polylist count=\"1\">" + input + "<vcount>1000000000</vcount><p>0 1 2</p></polylist>"),
            "DAE: <polylist> count=\"1\": <vcount> sums to 1000000000 vertices, <p> holds 3");
  EXPECT_EQ(dae("<polylist count=\"1000000000\">" + input + "<vcount>3</vcount><p>0 1 2</p></polylist>"),
            "DAE: <polylist> count=\"1000000000\" needs 1000000000 <vcount> values, has 1");
  EXPECT_EQ(dae("<triangles count=\"1\"><input semantic=\"VERTEX\" source=\"#v\" offset=\"1000000000\"/>"
                "<p>0 1 2</p></triangles>"),
            "DAE: <triangles>: a <p> holds 3 indices, not a multiple of the 1000000001 inputs' offsets");
  EXPECT_EQ(dae("<lines count=\"1000000000\">" + input + "<p>0 1</p></lines>"),
            "DAE: <lines> count=\"1000000000\" is more lines than its <p> holds (2 vertices)");
  // Well-formed lists of each kind pass: two offsets, a polylist of a quad and a triangle.
  EXPECT_EQ(dae("<triangles count=\"1\">" + input +
                "<input semantic=\"NORMAL\" source=\"#s\" offset=\"1\"/><p>0 0 1 1 2 2</p></triangles>"),
            "");
  EXPECT_EQ(dae("<polylist count=\"2\">" + input + "<vcount>4 3</vcount><p>0 1 2 0 0 1 2</p></polylist>"),
            "");
  EXPECT_EQ(dae("<lines count=\"1\">" + input + "<p>0 1</p></lines>"), "");
}

// fuzz_mesh (heap-buffer-overflow read in TinyXML 2.6.2, finding 17): a DAE ending in the lead
// byte of a 2-byte UTF-8 sequence (0xC4). TinyXML takes the sequence length from the lead byte
// and steps over the terminating NUL, reading past the buffer (valgrind: 2 invalid reads; none
// with the last byte replaced). TinyXML is not instrumented, so ASan saw it only when stale
// bytes after the buffer sent it into strchr. DAE text must be UTF-8 (RFC 3629), checked
// before any XML parser sees it.
TEST(FuzzRegression, DaeThatIsNotUtf8IsRefusedBeforeTinyXml) {
  const std::string saved =
      payload::testing::regressionInput("mesh/crash-tinyxml-dae-truncated-utf8-at-end.dae.txt");
  const std::string dae = withoutFormatLine(saved);
  ASSERT_EQ(static_cast<unsigned char>(dae.back()), 0xC4u);
  std::string error;
  EXPECT_EQ(meshRefusal(dae, "dae"), "DAE: not UTF-8 text (byte 41)");
  const std::string doc = "<COLLADA><asset><title>";
  const auto title = [&](const std::string& bytes) {
    return payload::daeProblem(doc + bytes + "</title></asset></COLLADA>");
  };
  EXPECT_EQ(title("\xC4"), "DAE: not UTF-8 text (byte 23)");                     // lead byte, no continuation
  EXPECT_EQ(title("\xC0\xAF"), "DAE: not UTF-8 text (byte 23)");                 // overlong '/'
  EXPECT_EQ(title("\xED\xA0\x80"), "DAE: not UTF-8 text (byte 23)");             // a surrogate
  EXPECT_EQ(title("\xF4\x90\x80\x80"), "DAE: not UTF-8 text (byte 23)");         // above U+10FFFF
  EXPECT_EQ(title("Gr\xC3\xBC\xC3\x9F\x65 \xE2\x82\xAC \xF0\x9F\x98\x80"), "");  // 2-, 3- and 4-byte forms
}

// OBJ is read by our own reader (core/model/MeshObj.cpp), no longer by Assimp: Assimp 5.2's OBJ
// importer leaked (above) and fills a 16 MiB line cache for every file (48 MB written per
// file; most of fuzz_mesh's time). Assimp's OBJ importer is the independent expectation here:
// the same triangles (as position triples, from their smallest corner, winding kept) for
// files it reads, including quads, a concave quad, negative and v/vt/vn indices, homogeneous
// and coloured vertices, comments, groups, materials, points, lines and continued lines.
using Triangle = std::array<std::array<float, 3>, 3>;

std::vector<Triangle> canonical(std::vector<Triangle> triangles) {
  for (auto& t : triangles) std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
  std::sort(triangles.begin(), triangles.end());
  return triangles;
}

std::vector<Triangle> trianglesOf(const payload::TriangleMesh& mesh) {
  std::vector<Triangle> out;
  for (const auto& t : mesh.triangles) {
    Triangle tri;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3f& v = mesh.vertices[t[k]];
      tri[k] = {v.x(), v.y(), v.z()};
    }
    out.push_back(tri);
  }
  return canonical(out);
}

std::vector<Triangle> assimpTriangles(const std::string& obj) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFileFromMemory(
      obj.data(), obj.size(),
      aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices, "obj");
  EXPECT_NE(scene, nullptr) << importer.GetErrorString();
  std::vector<Triangle> out;
  for (unsigned m = 0; scene && m < scene->mNumMeshes; ++m) {
    const aiMesh* part = scene->mMeshes[m];
    for (unsigned f = 0; f < part->mNumFaces; ++f) {
      if (part->mFaces[f].mNumIndices != 3) continue;
      Triangle tri;
      for (int k = 0; k < 3; ++k) {
        const aiVector3D& v = part->mVertices[part->mFaces[f].mIndices[k]];
        tri[k] = {v.x, v.y, v.z};
      }
      out.push_back(tri);
    }
  }
  return canonical(out);
}

std::string sourceFile(const std::string& path) {
  std::ifstream in(std::string(PAYLOAD_SOURCE_DIR) + "/" + path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  EXPECT_FALSE(text.str().empty()) << path;
  return text.str();
}

TEST(FuzzRegression, ObjReaderGivesAssimpsTrianglesWithoutAssimp) {
  const std::vector<std::string> files = {
      sourceFile("models/twolink/meshes/base.obj"),
      sourceFile("tests/core/data/packages/fixture_pkg/meshes/cube.obj"),
      // quads with v/vt/vn and v//vn words, negative indices, groups, materials, smoothing
      "mtllib none.mtl\no part\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 2\nvt 0 0\nvn 0 0 1\n"
      "g top\nusemtl red\ns 1\nf 1/1/1 2/1/1 3/1/1 4/1/1\nf -5//1 -4//1 -1//1\n",
      // a concave quad (the corner (0.3, 0.3) is reflex): split there, not at the first corner
      "v 0 0 0\nv 1 0 0\nv 0.3 0.3 0\nv 0 1 0\nf 1 2 3 4\nf 2 3 4 1\nf 3 4 1 2\n",
      // homogeneous (w) and coloured vertices, a comment after data, points and lines skipped
      "# header\nv 2 4 6 2\nv 1 0 0 0.5 0.5 0.5\nv 0 1 0 # a comment\nf 1 2 3\nl 1 2\np 3\nf 1 2\n",
      // a line continued with a backslash, CRLF line ends, tabs
      "v 0 0 0\r\nv\t1 0 0\r\nv 0 1 0\r\nf 1 \\\r\n 2 3\r\n",
  };
  for (const std::string& obj : files) {
    std::string error;
    const payload::TriangleMesh mesh = payload::readMeshBuffer(obj, "obj", Eigen::Vector3d::Ones(), &error);
    EXPECT_EQ(error, "") << obj;
    const auto ours = trianglesOf(mesh), theirs = assimpTriangles(obj);
    EXPECT_FALSE(ours.empty()) << obj;
    EXPECT_EQ(ours, theirs) << obj;
  }
  // The concave quad: its two triangles cover its area 0.3 m² (shoelace), never more.
  std::string error;
  const payload::TriangleMesh concave = payload::readMeshBuffer(
      "v 0 0 0\nv 1 0 0\nv 0.3 0.3 0\nv 0 1 0\nf 1 2 3 4\n", "obj", Eigen::Vector3d::Ones(), &error);
  double area = 0.0;  // m²
  for (const auto& t : concave.triangles) {
    const Eigen::Vector3f a = concave.vertices[t[0]], b = concave.vertices[t[1]], c = concave.vertices[t[2]];
    area += 0.5 * (b - a).cross(c - a).norm();
  }
  EXPECT_NEAR(area, 0.3, 1e-6);
  // Refused with the line named: a vertex of 2 or 5 numbers, w = 0, a word that is no number.
  EXPECT_EQ(payload::objProblem("v 0 0\n"), "OBJ: line 1: a vertex needs 3, 4 or 6 finite numbers, has 2");
  EXPECT_EQ(payload::objProblem("v 0 0 0\nv 0 0 0 1 1\n"),
            "OBJ: line 2: a vertex needs 3, 4 or 6 finite numbers, has 5");
  EXPECT_EQ(payload::objProblem("v 1 1 1 0\n"), "OBJ: line 1: a vertex with w = 0");
  EXPECT_EQ(payload::objProblem("v 1 nan 1\n"),
            "OBJ: line 1: a vertex needs 3, 4 or 6 finite numbers ('nan')");
  // The vertex cap counts declared vertices, while reading.
  error.clear();
  EXPECT_TRUE(payload::readMeshBuffer(files[0], "obj", Eigen::Vector3d::Ones(), &error, 7).vertices.empty());
  EXPECT_EQ(error, "mesh has more vertices than the cap of 7");
}

}  // namespace
