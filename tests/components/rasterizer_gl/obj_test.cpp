// The OBJ reader: round trips of the procedural meshes, tangents from (u, v), and every kind of bad
// input failing with file:line (the reader is strict: a mesh we misread renders a wrong BTF frame).
#include "rasterizer_gl/mesh.h"

#include "btfcut/errors.h"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

namespace btf::gl {
namespace {

TEST(Obj, RoundTripKeepsPositionsUvsAndFrames) {
  const Mesh sphere = MakeSphere(1.0, 16);
  const Mesh read = ParseObj(FormatObj(sphere), "sphere.obj");
  // The reader numbers vertices in order of first use: compare corner by corner.
  ASSERT_EQ(read.vertices.size(), sphere.vertices.size());
  ASSERT_EQ(read.indices.size(), sphere.indices.size());
  for (std::size_t k = 0; k < read.indices.size(); ++k) {
    const Vertex& a = read.vertices[read.indices[k]];
    const Vertex& b = sphere.vertices[sphere.indices[k]];
    EXPECT_NEAR(glm::length(a.position - b.position), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::length(a.uv - b.uv), 0.0f, 1e-6f);
    const glm::vec3 t(a.tangent);
    EXPECT_NEAR(std::abs(glm::dot(t, a.normal)), 0.0f, 1e-5f);
    // Away from the poles (degenerate triangles there), the tangent from (u, v) follows the
    // analytic one (along increasing u) with the same handedness.
    if (std::abs(b.normal.z) < 0.9f) {
      EXPECT_GT(glm::dot(t, glm::vec3(b.tangent)), 0.97f) << k;
      EXPECT_FLOAT_EQ(a.tangent.w, 1.0f) << k;
    }
  }
}

TEST(Obj, QuadsAreFannedAndNegativeIndicesCountBack) {
  const Mesh m = ParseObj(
      "# a unit quad\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1 0\nvn 0 0 1\n"
      "o quad\ng g\ns off\nusemtl m\nf -4/-4/-1 -3/-3/-1 -2/-2/-1 -1/-1/-1\n",
      "quad.obj");
  EXPECT_EQ(m.TriangleCount(), 2u);
  EXPECT_EQ(m.vertices.size(), 4u);
  for (const Vertex& v : m.vertices) {
    EXPECT_NEAR(v.tangent.x, 1.0f, 1e-6f);
    EXPECT_FLOAT_EQ(v.tangent.w, 1.0f);
  }
  // Mirrored (u decreasing along +x): the frame flips handedness instead of lying about it.
  const Mesh mirrored =
      ParseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 1 0\nvt 0 0\nvt 1 1\nvn 0 0 1\nf 1/1/1 2/2/1 3/3/1\n", "m.obj");
  EXPECT_NEAR(mirrored.vertices[0].tangent.x, -1.0f, 1e-6f);
  EXPECT_FLOAT_EQ(mirrored.vertices[0].tangent.w, -1.0f);
}

// Finite values at the ends of float range: a normal whose squared length overflows a float, and
// positions whose differences overflow. The fuzzer found the first giving a zero normal and a NaN
// frame; the reader must give unit vectors, exactly perpendicular to 1e-6 (float rounding).
TEST(Obj, ExtremeFiniteValuesGiveAUnitFrame) {
  const Mesh m = ParseObj(
      "v 3e38 0 0\nv -3e38 0 0\nv 0 3e38 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 5 0 1.7e35\n"
      "f 1/1/1 2/2/1 3/3/1\n",
      "extreme.obj");
  ASSERT_EQ(m.vertices.size(), 3u);
  for (const Vertex& v : m.vertices) {
    EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-6f);
    EXPECT_NEAR(v.normal.z, 1.0f, 1e-6f);
    const glm::vec3 t(v.tangent);
    EXPECT_NEAR(glm::length(t), 1.0f, 1e-6f);
    EXPECT_NEAR(glm::dot(t, v.normal), 0.0f, 1e-6f);
  }
}

void ExpectError(const std::string& text, const std::string& where, const std::string& what) {
  try {
    ParseObj(text, "bad.obj");
    ADD_FAILURE() << "accepted: " << text;
  } catch (const DataError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(where), std::string::npos) << message;
    EXPECT_NE(message.find(what), std::string::npos) << message;
  }
}

TEST(Obj, BadInputNamesFileAndLine) {
  const std::string head = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n";
  ExpectError(head + "f 1/1/1 2/1/1 4/1/1\n", "bad.obj:6", "position index 4 out of range");
  ExpectError(head + "f 1//1 2//1 3//1\n", "bad.obj:6", "needs v/vt/vn");
  ExpectError(head + "f 1 2 3\n", "bad.obj:6", "needs v/vt/vn");
  ExpectError(head + "f 1/1/1 2/1/1\n", "bad.obj:6", "at least 3 corners");
  ExpectError(head + "f 1/1/1 2/1/1 3/1/2\n", "bad.obj:6", "normal index 2 out of range");
  ExpectError(head + "f 1/1/1 2/1/1 3/0/1\n", "bad.obj:6", "bad texture coordinate index");
  ExpectError("v 0 0 nan\n", "bad.obj:1", "not a finite number");
  ExpectError("v 0 0\n", "bad.obj:1", "expected 'v x y z'");
  ExpectError("v 0 0 0 1\n", "bad.obj:1", "expected 'v x y z'");
  ExpectError("\n\nvt 0 0 0.5\n", "bad.obj:3", "expected 'vt u v'");
  ExpectError("v 0 0 0\nvn 0 0 0\nvt 0 0\nf 1/1/1 1/1/1 1/1/1\n", "bad.obj:4", "zero length");
  ExpectError("curv 0 1 2\n", "bad.obj:1", "unsupported OBJ statement 'curv'");
  ExpectError(head, "bad.obj", "no faces");
  EXPECT_THROW(ReadObj("/nonexistent/mesh.obj"), IoError);
}

TEST(Meshes, ProceduralMeshesAreClosedWhereTheyShouldBe) {
  EXPECT_EQ(MakePlane(2, 0).TriangleCount(), 2u);
  EXPECT_EQ(MakeSphere(1, 32).TriangleCount(), 32u * 16u * 2u);
  EXPECT_EQ(MakeCylinder(1, 2, 32).TriangleCount(), 64u);
  EXPECT_NEAR(MakeSphere(2, 32).BoundingRadius(), 2.0f, 1e-5f);
  EXPECT_THROW(MakeSphere(1, 2), Error);
}

}  // namespace
}  // namespace btf::gl
