// glissade's own STL reader: binary and ASCII files as CAD tools and description packages write
// them (triangle soups, welded by readMeshFile into connected meshes), and refusals that name
// the file, the line or the triangle, the value and what was expected.
#include "glissade/io/stl_mesh.h"

#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <string>

#include "engine/file_check.h"
#include "engine/io/mesh_fixtures.h"
#include "glissade/geometry/convex_decomposition.h"
#include "glissade/io/input_error.h"
#include "glissade/io/mesh_file.h"

namespace glissade {
namespace {

using testing::writeTempFile;

std::string stlRefusal(const std::string& bytes) {
  return testing::refusalOf([](const std::string& path) { readMeshFile(path); }, "stl_mesh_test.stl", bytes);
}

// `bytes` with the binary count (bytes 80 to 83) set to `count`
std::string withCount(std::string bytes, std::uint32_t count) {
  for (int k = 0; k < 4; ++k) bytes[80 + k] = static_cast<char>(count >> (8 * k) & 0xff);
  return bytes;
}

TEST(StlMesh, ABinarySoupOfATorusReadsAsTheClosedTorus) {
  const TriangleSoup torus = testing::torusMesh(0.3, 0.1, 64, 32);
  const std::string path = writeTempFile("torus.stl", testing::binaryStlBytes(torus));
  const TriangleSoup soup = readStlMesh(path);
  EXPECT_EQ(soup.vertices.size(), 3 * torus.triangles.size());  // the file's soup, as written
  const TriangleSoup mesh = readMeshFile(path);
  EXPECT_EQ(mesh.vertices.size(), torus.vertices.size());
  ASSERT_EQ(mesh.triangles.size(), torus.triangles.size());
  EXPECT_EQ(testing::openEdges(mesh), 0);
  // the volume of the double-precision torus, to the file's float32 rounding
  EXPECT_NEAR(meshVolume(mesh), meshVolume(torus), 1e-6 * meshVolume(torus));
}

TEST(StlMesh, AsciiAndBinaryFilesOfOneShapeReadTheSame) {
  const TriangleSoup torus = testing::torusMesh(0.3, 0.1, 32, 16);
  const TriangleSoup binary = readMeshFile(writeTempFile("torus.stl", testing::binaryStlBytes(torus)));
  const TriangleSoup ascii = readMeshFile(writeTempFile("torus-ascii.STL", testing::asciiStlText(torus)));
  ASSERT_EQ(ascii.vertices.size(), binary.vertices.size());
  ASSERT_EQ(ascii.triangles, binary.triangles);
  for (std::size_t i = 0; i < ascii.vertices.size(); ++i) {
    EXPECT_LE((ascii.vertices[i] - binary.vertices[i]).norm(), 1e-7);
  }
}

TEST(StlMesh, ReadsTheVariantsThatToolsWrite) {
  const TriangleSoup torus = testing::torusMesh(0.3, 0.1, 12, 6);
  // a binary header that begins with "solid" (SolidWorks), and padding after the last triangle
  EXPECT_EQ(readMeshFile(writeTempFile("solidworks.stl", testing::binaryStlBytes(torus, "solid part"))).triangles.size(),
            torus.triangles.size());
  EXPECT_EQ(readMeshFile(writeTempFile("padded.stl", testing::binaryStlBytes(torus) + std::string(16, '\0'))).triangles.size(),
            torus.triangles.size());
  // upper-case keywords, CRLF line ends, two solids, a quad as a fan
  const std::string text =
      "SOLID a\r\nFACET NORMAL 0 0 1\r\nOUTER LOOP\r\nVERTEX 0 0 0\r\nVERTEX 1 0 0\r\nVERTEX 1 1 0\r\nVERTEX 0 1 0\r\n"
      "ENDLOOP\r\nENDFACET\r\nENDSOLID a\r\nsolid b\nfacet normal 0 0 1\nouter loop\nvertex 0 0 1\n"
      "vertex 1 0 1\nvertex +1e0 1 1.0\nendloop\nendfacet\nendsolid b\n";
  const TriangleSoup mixed = readMeshFile(writeTempFile("mixed.stl", text));
  EXPECT_EQ(mixed.triangles.size(), 3u);
  EXPECT_EQ(mixed.vertices.size(), 7u);
}

TEST(StlMesh, ReadsAMeshOfMoreThan100000Triangles) {
  const TriangleSoup torus = testing::torusMesh(0.3, 0.1, 400, 130);  // 104,000 triangles
  const TriangleSoup mesh = readMeshFile(writeTempFile("fine.stl", testing::binaryStlBytes(torus)));
  EXPECT_EQ(mesh.triangles.size(), 104000u);
  EXPECT_EQ(mesh.vertices.size(), torus.vertices.size());
  EXPECT_EQ(testing::openEdges(mesh), 0);
}

TEST(StlMesh, RefusesBinaryFilesThatDoNotHoldTheirTriangles) {
  const TriangleSoup torus = testing::torusMesh(0.3, 0.1, 8, 4);  // 64 triangles, 3284 bytes
  const std::string good = testing::binaryStlBytes(torus);
  // no triangles
  EXPECT_NE(stlRefusal(withCount(good.substr(0, 84), 0)).find("stl_mesh_test.stl: triangle count: 0: expected at least one triangle"),
            std::string::npos);
  // truncated in the middle of a triangle: the count is past the file's end
  const std::string truncated = stlRefusal(good.substr(0, good.size() - 20));
  EXPECT_NE(truncated.find("triangle count: 64: expected at most 63 triangles, as many as the file's 3264 bytes hold"),
            std::string::npos) << truncated;
  // a count past the end that wraps a 32-bit size computation (85,899,346 x 50 = 2^32 + 4)
  const std::string wrapped = stlRefusal(withCount(good, 85899346u));
  EXPECT_NE(wrapped.find("triangle count: 85899346: expected at most 64 triangles"), std::string::npos) << wrapped;
  // shorter than the header
  EXPECT_NE(stlRefusal(std::string(40, '\x01')).find("header: 40 bytes: expected a binary STL's 80-byte header"),
            std::string::npos);
  // a NaN corner names its triangle
  std::string nan = good;
  const float quiet_nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(&nan[84 + 50 * 6 + 12 + 12 + 4], &quiet_nan, 4);
  const std::string refused = stlRefusal(nan);
  EXPECT_NE(refused.find("triangle 7 vertex 2: "), std::string::npos) << refused;
  EXPECT_NE(refused.find("expected finite coordinates"), std::string::npos) << refused;
}

TEST(StlMesh, RefusesAsciiFilesWithTheirLine) {
  EXPECT_NE(stlRefusal("solid empty\nendsolid empty\n").find("stl_mesh_test.stl:2: facets: none: expected an STL with at least one facet"),
            std::string::npos);
  const std::string facet = "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n";
  EXPECT_NE(stlRefusal(facet + "vertex nan 1 0\nendloop\nendfacet\nendsolid s\n")
                .find("stl_mesh_test.stl:6: vertex x: nan: expected a finite number"),
            std::string::npos);
  EXPECT_NE(stlRefusal(facet + "vertex 0 1 0\nendloop\nendfacet\n").find(":9: file: ends inside a solid: expected 'facet' or 'endsolid' (is the file truncated?)"),
            std::string::npos);
  EXPECT_NE(stlRefusal(facet + "vertex 0 1 0\n").find(":7: keyword: (the file's end): expected 'vertex' or 'endloop'"),
            std::string::npos);
  EXPECT_NE(stlRefusal(facet + "endloop\nendfacet\nendsolid s\n").find(":6: facet: 2 vertices: expected a facet of at least 3 vertices"),
            std::string::npos);
  EXPECT_NE(stlRefusal(facet + "vertex 0 1 zero\n").find(":6: vertex z: zero: expected a number"), std::string::npos);
}

}  // namespace
}  // namespace glissade
