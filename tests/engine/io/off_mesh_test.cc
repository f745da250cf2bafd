// glissade's own OFF reader: the format's corners as the world writes them, and refusals that
// name the file, the line and the value.
#include "glissade/io/off_mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "engine/file_check.h"
#include "glissade/geometry/convex_decomposition.h"
#include "glissade/io/input_error.h"
#include "glissade/io/mesh_file.h"

namespace glissade {
namespace {

const std::string kTetrahedron = "OFF\n# a comment\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
                                 "3 0 1 2\n3 0 1 3\n3 0 2 3\n3 1 2 3\n";

// A unit cube as six quads, outward (counter-clockwise seen from outside), vertex i at
// (i & 1, i >> 1 & 1, i >> 2 & 1)
const std::string kCubeVertices = "0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n";
const std::string kCubeFaces = "4 0 2 3 1\n4 4 5 7 6\n4 0 1 5 4\n4 2 6 7 3\n4 0 4 6 2\n4 1 3 7 5\n";

using testing::writeTempFile;

std::string offRefusal(const std::string& bytes, bool allow_points_only = false) {
  return testing::refusalOf([&](const std::string& path) { readOffMesh(path, allow_points_only); },
                            "off_mesh_test.off", bytes);
}

TriangleSoup read(const std::string& name, const std::string& bytes) {
  return readMeshFile(writeTempFile(name, bytes), false);
}

TEST(OffMesh, ReadsATetrahedronThroughTheMeshReader) {
  const TriangleSoup mesh = read("tetra.off", kTetrahedron);
  ASSERT_EQ(mesh.vertices.size(), 4u);
  EXPECT_EQ(mesh.vertices[3], Eigen::Vector3d(0, 0, 1));
  ASSERT_EQ(mesh.triangles.size(), 4u);
  EXPECT_EQ(mesh.triangles[3], (std::array<int, 3>{1, 2, 3}));
}

TEST(OffMesh, SplitsPolygonsIntoFansThatEncloseTheirVolume) {
  // the cube's quads, two triangles each; the volume by the divergence theorem is the cube's
  const TriangleSoup cube = read("cube.off", "OFF\n8 6 12\n" + kCubeVertices + kCubeFaces);
  ASSERT_EQ(cube.triangles.size(), 12u);
  EXPECT_NEAR(meshVolume(cube), 1.0, 1e-12);
  // a pentagon is three triangles; a point and a line are left out
  const TriangleSoup pentagon =
      read("pentagon.off", "OFF\n5 3 0\n1 0 0\n0.31 0.95 0\n-0.81 0.59 0\n-0.81 -0.59 0\n0.31 -0.95 0\n"
                           "5 0 1 2 3 4\n1 0\n2 0 1\n");
  ASSERT_EQ(pentagon.triangles.size(), 3u);
  EXPECT_EQ(pentagon.triangles[2], (std::array<int, 3>{0, 3, 4}));
}

TEST(OffMesh, ReadsTheHeaderVariantsThatToolsWrite) {
  const std::string cube_body = kCubeVertices + kCubeFaces;
  // counts on the keyword's line; ModelNet's keyword glued to the first count; no keyword at all;
  // no edge count; a first count of 4 without the keyword (4 vertices, not the 4OFF prefix)
  for (const std::string& header : {std::string("OFF 8 6 0\n"), std::string("OFF8 6 0\n"), std::string("8 6 0\n"),
                                    std::string("OFF\n8 6\n"), std::string("# made by hand\n\nOFF\n\n8   6\t0 # counts\n")}) {
    const TriangleSoup cube = read("header.off", header + cube_body);
    EXPECT_EQ(cube.triangles.size(), 12u) << header;
    EXPECT_NEAR(meshVolume(cube), 1.0, 1e-12) << header;
  }
  EXPECT_EQ(read("four.off", "4 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 1 2 3\n").vertices.size(), 4u);
  // \r\n and \r line ends, a UTF-8 byte order mark, '+' signs and exponents
  std::string crlf = kTetrahedron, cr = kTetrahedron;
  for (std::size_t i = crlf.find('\n'); i != std::string::npos; i = crlf.find('\n', i + 2)) crlf.replace(i, 1, "\r\n");
  for (char& c : cr) c = c == '\n' ? '\r' : c;
  EXPECT_EQ(read("crlf.off", crlf).triangles.size(), 4u);
  EXPECT_EQ(read("cr.off", cr).triangles.size(), 4u);
  EXPECT_EQ(read("bom.off", "\xef\xbb\xbf" + kTetrahedron).triangles.size(), 4u);
  const TriangleSoup signs = read("signs.off", "OFF\n3 1 0\n+1e-3 0 0\n0 -2.5E+1 0\n0 0 .5\n3 0 1 2\n");
  EXPECT_EQ(signs.vertices[0].x(), 1e-3);
  EXPECT_EQ(signs.vertices[1].y(), -25.0);
  EXPECT_EQ(signs.vertices[2].z(), 0.5);
}

TEST(OffMesh, LeavesOutNormalsColoursAndTextureCoordinates) {
  // COFF: RGBA after each vertex, and a face colour after each face's indices; NOFF: normals;
  // STCNOFF: normals, colours and texture coordinates; all left out
  const TriangleSoup coloured =
      read("coloured.off", "COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n3 0 1 2 0.5 0.5 0.5\n");
  EXPECT_EQ(coloured.vertices[1], Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(coloured.triangles.size(), 1u);
  const TriangleSoup normals = read("normals.off", "NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n");
  EXPECT_EQ(normals.vertices[2], Eigen::Vector3d(0, 1, 0));
  const TriangleSoup all =
      read("all.off", "STCNOFF\n3 1 0\n0 0 2 0 0 1 1 1 1 1 0 0\n1 0 2 0 0 1 1 1 1 1 1 0\n0 1 2 0 0 1 1 1 1 1 0 1\n3 0 1 2\n");
  EXPECT_EQ(all.vertices[0], Eigen::Vector3d(0, 0, 2));
  // 4OFF: homogeneous coordinates, divided by w; nOFF 2: a 2-D mesh in z = 0; 4nOFF 3: x y z w
  const TriangleSoup homogeneous = read("homogeneous.off", "4OFF\n3 1 0\n2 4 6 2\n1 0 0 1\n0 1 0 0.5\n3 0 1 2\n");
  EXPECT_EQ(homogeneous.vertices[0], Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(homogeneous.vertices[2], Eigen::Vector3d(0, 2, 0));
  const TriangleSoup flat = read("flat.off", "nOFF 2\n3 1 0\n0 0\n1 0\n0 1\n3 0 1 2\n");
  EXPECT_EQ(flat.vertices[1], Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(read("4n.off", "4nOFF\n3\n3 1 0\n2 0 0 2\n0 2 0 2\n0 0 2 2\n3 0 1 2\n").vertices[2],
            Eigen::Vector3d(0, 0, 1));
}

TEST(OffMesh, RefusesTheHeaderNamingItsLine) {
  std::string message = offRefusal("# made by hand\nnot an off file");
  EXPECT_NE(message.find("off_mesh_test.off:2: header: not: expected an OFF header"), std::string::npos) << message;
  message = offRefusal("OFFSET\n3 1 0\n");
  EXPECT_NE(message.find(":1: header: OFFSET: expected an OFF header"), std::string::npos) << message;
  message = offRefusal("OFF BINARY\n\x01\x02");
  EXPECT_NE(message.find(":1: header: OFF BINARY: expected an ASCII OFF file (binary OFF is not read"),
            std::string::npos)
      << message;
  message = offRefusal("nOFF 4\n3 1 0\n0 0 0 0\n3 0 0 0\n");
  EXPECT_NE(message.find(":1: dimension: 4: expected a vertex dimension of 2 or 3 after nOFF"), std::string::npos)
      << message;
  message = offRefusal(std::string("\xff\xfeO\0F\0F\0", 8));
  EXPECT_NE(message.find(":1: file: a UTF-16 or UTF-32 byte order mark"), std::string::npos) << message;
  EXPECT_NE(offRefusal("").find("off_mesh_test.off: file: (empty file): expected an OFF file"), std::string::npos);
  EXPECT_NE(offRefusal("# nothing\n\n").find(":2: file: only comments: expected an OFF file"), std::string::npos);
  message = offRefusal("OFF\n");
  EXPECT_NE(message.find(":1: counts: (end of file): expected the counts after the header"), std::string::npos)
      << message;
  message = offRefusal("OFF\n3 1 0 0 0 0\n");
  EXPECT_NE(message.find(":2: counts: 3 1 0 0 0 0: expected the counts alone on their line"), std::string::npos)
      << message;
  message = offRefusal("OFF\n3 -1 0\n");
  EXPECT_NE(message.find(":2: face count: -1: expected an integer in [0, 1e9]"), std::string::npos) << message;
  message = offRefusal("OFF\n3 2000000000 0\n");
  EXPECT_NE(message.find(":2: face count: 2000000000: expected an integer in [0, 1e9]"), std::string::npos) << message;
  message = offRefusal("OFF\n0 0 0\n");
  EXPECT_NE(message.find(":2: vertex count: 0: expected at least one vertex"), std::string::npos) << message;
  // the fuzzer's input: "OFF4 555...54.0": 4 vertices, and a face count that is not an integer
  message = offRefusal("OFF4 " + std::string(80, '5') + "4.0");
  EXPECT_NE(message.find(":1: face count: 5555555555"), std::string::npos) << message;
  EXPECT_NE(message.find("...: expected an integer in [0, 1e9]"), std::string::npos) << message;
}

TEST(OffMesh, NeverHoldsMoreThanTheFileDoes) {
  // a header declaring a billion vertices in a file of a few bytes is refused where the file
  // ends (the vertices are grown as they are read, never reserved from the counts)
  std::string message = offRefusal("OFF\n1000000000 1000000000 0\n0 0 0\n1 0 0\n0 1 0\n");
  EXPECT_NE(message.find(":5: vertices: the file ends after 3 of 1000000000: expected as many as the counts on "
                         "line 2 declare"),
            std::string::npos)
      << message;
  message = offRefusal("OFF\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n");
  EXPECT_NE(message.find(":7: faces: the file ends after 1 of 4"), std::string::npos) << message;
  // the fuzzer's input (off-face-past-a-vertical-tab): a vertical tab separates values on a line,
  // it does not end it, so the fourth face is missing
  message = offRefusal("OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 1 3\n3 0 2 3\v3 1 2 3\n");
  EXPECT_NE(message.find(":9: faces: the file ends after 3 of 4"), std::string::npos) << message;
  // a face's count past the values on its line
  message = offRefusal("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n200 0 1 2\n");
  EXPECT_NE(message.find(":6: face 1: 200 vertices, 3 values after the count: expected as many vertex indices"),
            std::string::npos)
      << message;
}

TEST(OffMesh, RefusesBadValuesNamingTheVertexOrFace) {
  const std::string header = "OFF\n3 1 0\n";
  std::string message = offRefusal(header + "0 0 0\n1 0\n0 1 0\n3 0 1 2\n");
  EXPECT_NE(message.find(":4: vertex 2: 2 values: expected 3 coordinates"), std::string::npos) << message;
  message = offRefusal(header + "0 0 0\n1 0 inf\n0 1 0\n3 0 1 2\n");
  EXPECT_NE(message.find(":4: vertex 2: inf: expected a finite number"), std::string::npos) << message;
  message = offRefusal(header + "0 0 0\n1 0 1e999\n0 1 0\n3 0 1 2\n");
  EXPECT_NE(message.find(":4: vertex 2: 1e999: expected a finite number"), std::string::npos) << message;
  message = offRefusal(header + "0 0 0\n1 0 0,5\n0 1 0\n3 0 1 2\n");
  EXPECT_NE(message.find(":4: vertex 2: 0,5: expected a finite number"), std::string::npos) << message;
  message = offRefusal("4OFF\n3 1 0\n0 0 0 1\n1 0 0 0\n0 1 0 1\n3 0 1 2\n");
  EXPECT_NE(message.find(":4: vertex 2: w = 0: expected a homogeneous coordinate w other than 0"), std::string::npos)
      << message;
  message = offRefusal(header + "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n");
  EXPECT_NE(message.find(":6: face 1 vertex 3: 3: expected a vertex index in 0..2"), std::string::npos) << message;
  message = offRefusal(header + "0 0 0\n1 0 0\n0 1 0\n3 0 1 1.5\n");
  EXPECT_NE(message.find(":6: face 1 vertex 3: 1.5: expected a vertex index in 0..2"), std::string::npos) << message;
  message = offRefusal(header + "0 0 0\n1 0 0\n0 1 0\nthree 0 1 2\n");
  EXPECT_NE(message.find(":6: face 1: three: expected a vertex count"), std::string::npos) << message;
  // points without faces are a cloud, not a mesh, unless asked for
  const std::string points = "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n";
  EXPECT_NE(offRefusal(points).find("file: 3 points, no faces: expected a triangle mesh"), std::string::npos);
  EXPECT_EQ(offRefusal(points, true), "");
}

}  // namespace
}  // namespace glissade
