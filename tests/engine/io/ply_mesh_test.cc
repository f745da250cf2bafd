// glissade's own PLY reader: one cube written as the world writes PLY files (ASCII, binary of
// both byte orders, vertices of float, double or short, face lists of any count and index type,
// extra properties, comments, other elements before and after) reads back as that cube, every
// coordinate and every triangle; polygons become fans, points and lines are left out; and what
// is not a mesh is refused naming the file and the field.
#include "glissade/io/ply_mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <set>

#include "file_check.h"

namespace glissade {
namespace {

using testing::refusalOf;
using testing::writeTempFile;

// The unit cube: 8 corners, 6 square faces, counter-clockwise seen from outside.
const double kCorners[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                               {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
const int kSquares[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                            {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};

// Appends `v` as `bytes` bytes in the given byte order.
template <typename T>
void put(std::string* out, T v, bool big_endian) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof v);
  for (std::size_t i = 0; i < sizeof v; ++i) out->push_back(b[big_endian ? sizeof v - 1 - i : i]);
}

struct Layout {
  std::string format;      // ascii, binary_little_endian, binary_big_endian
  std::string coordinate;  // float, double, short
  std::string count;       // uchar, int, ushort
  std::string index;       // int, uint, short
};

// The cube as a PLY file of that layout, with colours, normals, comments and a camera element
// before the vertices and a material after the faces.
std::string cubeFile(const Layout& l) {
  std::string h = "ply\nformat " + l.format + " 1.0\ncomment made by a scanner\nobj_info 2 scans\n"
                  "element camera 1\nproperty float view_px\nproperty float view_py\n"
                  "element vertex 8\nproperty uchar red\nproperty " + l.coordinate + " x\nproperty " +
                  l.coordinate + " y\nproperty " + l.coordinate + " z\nproperty float nx\n"
                  "comment between elements\n"
                  "element face 6\nproperty list " + l.count + " " + l.index + " vertex_indices\n"
                  "property uchar flags\n"
                  "element material 1\nproperty uchar ambient_red\nend_header\n";
  const bool ascii = l.format == "ascii";
  const bool big = l.format == "binary_big_endian";
  std::string body;
  auto scalar = [&](const std::string& type, double v) {
    if (ascii) {
      char text[32];
      if (type == "float" || type == "double") std::snprintf(text, sizeof text, "%.2f", v);
      else std::snprintf(text, sizeof text, "%d", static_cast<int>(v));
      body += (body.empty() || body.back() == '\n' ? "" : " ") + std::string(text);
    } else if (type == "float") put(&body, static_cast<float>(v), big);
    else if (type == "double") put(&body, v, big);
    else if (type == "short") put(&body, static_cast<std::int16_t>(v), big);
    else if (type == "ushort") put(&body, static_cast<std::uint16_t>(v), big);
    else if (type == "uchar") put(&body, static_cast<std::uint8_t>(v), big);
    else if (type == "int") put(&body, static_cast<std::int32_t>(v), big);
    else if (type == "uint") put(&body, static_cast<std::uint32_t>(v), big);
  };
  auto end_line = [&] { if (ascii) body += "\n"; };
  scalar("float", 0.5), scalar("float", -0.25), end_line();
  for (const auto& c : kCorners) {
    scalar("uchar", 200), scalar(l.coordinate, c[0]), scalar(l.coordinate, c[1]), scalar(l.coordinate, c[2]);
    scalar("float", 1.0), end_line();
  }
  for (const auto& s : kSquares) {
    scalar(l.count, 4);
    for (int i : s) scalar(l.index, i);
    scalar("uchar", 7), end_line();
  }
  scalar("uchar", 9), end_line();
  return h + body;
}

void expectCube(const TriangleSoup& mesh, const std::string& what) {
  ASSERT_EQ(mesh.vertices.size(), 8u) << what;
  for (int v = 0; v < 8; ++v) {
    for (int a = 0; a < 3; ++a) EXPECT_EQ(mesh.vertices[v][a], kCorners[v][a]) << what << " vertex " << v;
  }
  // each square as the fan (a, b, c), (a, c, d)
  ASSERT_EQ(mesh.triangles.size(), 12u) << what;
  for (int f = 0; f < 6; ++f) {
    const int* s = kSquares[f];
    EXPECT_EQ(mesh.triangles[2 * f], (std::array<int, 3>{s[0], s[1], s[2]})) << what << " face " << f;
    EXPECT_EQ(mesh.triangles[2 * f + 1], (std::array<int, 3>{s[0], s[2], s[3]})) << what << " face " << f;
  }
}

TEST(PlyMesh, ReadsTheCubeInEveryLayout) {
  int layouts = 0;
  for (const std::string format : {"ascii", "binary_little_endian", "binary_big_endian"}) {
    for (const std::string coordinate : {"float", "double", "short"}) {
      for (const auto& [count, index] : {std::pair<std::string, std::string>{"uchar", "int"}, {"int", "uint"},
                                         {"ushort", "short"}}) {
        const Layout l{format, coordinate, count, index};
        const std::string what = format + " " + coordinate + " list " + count + " " + index;
        expectCube(readPlyMesh(writeTempFile("cube.ply", cubeFile(l))), what);
        ++layouts;
      }
    }
  }
  EXPECT_EQ(layouts, 27);
}

TEST(PlyMesh, ALargeBinaryFileReadsBackEveryValue) {
  // a 160 x 160 grid as a phone's scan writes it: 29 bytes a vertex (a colour byte, double
  // coordinates, a float normal), 13 a triangle, 1.4 MB in all, so that values straddle the
  // reader's buffer (64 KiB) at many offsets; both byte orders
  constexpr int kN = 160;
  auto corner = [](int i, int j) {
    return Eigen::Vector3d(0.01 * i, 0.02 * j + 1e-9 * i, 0.3 * std::sin(0.1 * i + 0.2 * j));
  };
  for (const bool big : {false, true}) {
    std::string file = std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
                       " 1.0\nelement vertex " + std::to_string(kN * kN) +
                       "\nproperty uchar red\nproperty double x\nproperty double y\nproperty double z\n"
                       "property float nx\nelement face " + std::to_string(2 * (kN - 1) * (kN - 1)) +
                       "\nproperty list uchar uint vertex_indices\nend_header\n";
    for (int i = 0; i < kN; ++i) {
      for (int j = 0; j < kN; ++j) {
        const Eigen::Vector3d p = corner(i, j);
        put(&file, static_cast<std::uint8_t>(i + j), big);
        for (int a = 0; a < 3; ++a) put(&file, p[a], big);
        put(&file, 1.0f, big);
      }
    }
    std::vector<std::array<int, 3>> triangles;
    for (int i = 0; i + 1 < kN; ++i) {
      for (int j = 0; j + 1 < kN; ++j) {
        const int v = i * kN + j;
        triangles.push_back({v, v + kN, v + kN + 1});
        triangles.push_back({v, v + kN + 1, v + 1});
      }
    }
    for (const auto& t : triangles) {
      put(&file, std::uint8_t{3}, big);
      for (int v : t) put(&file, static_cast<std::uint32_t>(v), big);
    }
    ASSERT_GT(file.size(), 20u * 65536u);
    const TriangleSoup mesh = readPlyMesh(writeTempFile("grid.ply", file));
    ASSERT_EQ(mesh.vertices.size(), static_cast<std::size_t>(kN * kN));
    int wrong = 0;
    for (int i = 0; i < kN; ++i) {
      for (int j = 0; j < kN; ++j) wrong += mesh.vertices[i * kN + j] == corner(i, j) ? 0 : 1;
    }
    EXPECT_EQ(wrong, 0) << (big ? "big" : "little") << " endian";
    EXPECT_EQ(mesh.triangles, triangles) << (big ? "big" : "little") << " endian";
  }
}

TEST(PlyMesh, SplitsPolygonsIntoFansAndLeavesOutPointsAndLines) {
  const std::string file = "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\n"
                           "property float z\nelement face 3\nproperty list uchar int vertex_index\nend_header\n"
                           "0 0 0\n1 0 0\n1 1 0\n0.5 1.5 0\n0 1 0\n5 0 1 2 3 4\n2 0 1\n1 4\n";
  const TriangleSoup mesh = readPlyMesh(writeTempFile("pentagon.ply", file));
  ASSERT_EQ(mesh.triangles.size(), 3u);
  EXPECT_EQ(mesh.triangles[0], (std::array<int, 3>{0, 1, 2}));
  EXPECT_EQ(mesh.triangles[2], (std::array<int, 3>{0, 3, 4}));
  // a point cloud: vertices only, where the caller takes one
  const std::string cloud = "ply\nformat ascii 1.0\nelement vertex 2\nproperty double x\nproperty double y\n"
                            "property double z\nend_header\n1 2 3\n4 5 6\n";
  EXPECT_EQ(readPlyMesh(writeTempFile("cloud.ply", cloud), true).vertices.size(), 2u);
  EXPECT_NE(refusalOf([](const std::string& p) { readPlyMesh(p); }, "cloud.ply", cloud)
                .find("2 points, no faces: expected a triangle mesh"),
            std::string::npos);
}

TEST(PlyMesh, RefusesWhatIsNotAMeshNamingTheField) {
  const auto refusal = [](const std::string& bytes) {
    return refusalOf([](const std::string& p) { readPlyMesh(p); }, "bad.ply", bytes);
  };
  const std::string start = "ply\nformat ascii 1.0\n";
  const std::string xyz = "property float x\nproperty float y\nproperty float z\n";
  EXPECT_NE(refusal(start + "element vertex 3\n" + xyz + "element face 1\nproperty list uchar int vertex_indices\n"
                    "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n")
                .find("face 1 vertex 3: 3.000000: expected a vertex index in 0..2"),
            std::string::npos);
  EXPECT_NE(refusal(start + "element vertex 1\nproperty float x\nproperty float y\nend_header\n0 0\n")
                .find("element vertex: no property x, y or z"),
            std::string::npos);
  EXPECT_NE(refusal(start + "element face 0\nproperty list uchar int vertex_indices\nend_header\n")
                .find("element vertex: (missing)"),
            std::string::npos);
  EXPECT_NE(refusal(start + "element vertex 3\n" + xyz + "element face 1\nproperty list uchar int other\n"
                    "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
                .find("no vertex_indices list"),
            std::string::npos);
  // a binary NaN, and a header that declares far more vertices than the file holds (refused
  // before anything is allocated for them)
  std::string nan = "ply\nformat binary_little_endian 1.0\nelement vertex 1\n" + xyz + "end_header\n";
  put(&nan, 0.0f, false), put(&nan, std::numeric_limits<float>::quiet_NaN(), false), put(&nan, 0.0f, false);
  EXPECT_NE(refusal(nan).find("vertex 1: nan: expected finite coordinates"), std::string::npos) << refusal(nan);
  EXPECT_NE(refusal(start + "element vertex 4000000000000\n" + xyz + "end_header\n0 0 0\n").find("vertex"),
            std::string::npos);
}

}  // namespace
}  // namespace glissade
