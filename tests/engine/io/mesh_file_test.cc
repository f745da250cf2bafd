// readMeshFile on the files description packages and modelling tools write: COLLADA with its
// unit and up axis (in metres with Z up whatever assimp the system has), OBJ files of several
// objects, and every format welded into connected meshes.
#include "glissade/io/mesh_file.h"

#include <gtest/gtest.h>

#include <string>

#include "engine/file_check.h"
#include "engine/io/mesh_fixtures.h"
#include "glissade/io/input_error.h"

namespace glissade {
namespace {

using testing::writeTempFile;

// A box of 100 x 40 x 20 file units from the origin: eight corners, twelve triangles outward
TriangleSoup boxOfUnits() {
  TriangleSoup box;
  for (int i = 0; i < 8; ++i) box.vertices.emplace_back(100.0 * (i & 1), 40.0 * (i >> 1 & 1), 20.0 * (i >> 2 & 1));
  box.triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                   {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  return box;
}

Eigen::AlignedBox3d boundsOf(const TriangleSoup& mesh) {
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& v : mesh.vertices) box.extend(v);
  return box;
}

TEST(MeshFile, ACentimetreYUpColladaFileReadsInMetresWithZUp) {
  // the file's (x, y, z) in cm is (x, -z, y) / 100 in metres with Z up, its node's offset too
  const std::string path = writeTempFile(
      "box-cm-yup.dae", testing::colladaText(boxOfUnits(), "0.01", "Y_UP", Eigen::Vector3d(10, 0, 0)));
  const TriangleSoup mesh = readMeshFile(path);
  ASSERT_EQ(mesh.vertices.size(), 8u);
  EXPECT_EQ(mesh.triangles.size(), 12u);
  const Eigen::AlignedBox3d box = boundsOf(mesh);
  EXPECT_TRUE(box.min().isApprox(Eigen::Vector3d(0.1, -0.2, 0.0), 1e-6)) << box.min().transpose();
  EXPECT_TRUE(box.max().isApprox(Eigen::Vector3d(1.1, 0.0, 0.4), 1e-6)) << box.max().transpose();
  // every vertex is a corner mapped as stated
  for (const Eigen::Vector3d& v : mesh.vertices) {
    bool found = false;
    for (const Eigen::Vector3d& c : boxOfUnits().vertices) {
      found = found || (v - Eigen::Vector3d(c.x() + 10.0, -c.z(), c.y()) / 100.0).norm() < 1e-6;
    }
    EXPECT_TRUE(found) << v.transpose();
  }
}

TEST(MeshFile, ColladaUnitsAndUpAxesAreEachHonoured) {
  auto bounds = [](const std::string& name, const std::string& unit, const std::string& up) {
    return boundsOf(readMeshFile(writeTempFile(name, testing::colladaText(boxOfUnits(), unit, up, Eigen::Vector3d::Zero()))));
  };
  // millimetres with Z up: the file's axes as they are
  EXPECT_TRUE(bounds("mm-zup.dae", "0.001", "Z_UP").max().isApprox(Eigen::Vector3d(0.1, 0.04, 0.02), 1e-6));
  // no <unit> and no <up_axis>: metres, Y up (the schema's defaults)
  const Eigen::AlignedBox3d plain = bounds("plain.dae", "", "");
  EXPECT_TRUE(plain.min().isApprox(Eigen::Vector3d(0, -20, 0), 1e-6)) << plain.min().transpose();
  EXPECT_TRUE(plain.max().isApprox(Eigen::Vector3d(100, 0, 40), 1e-6)) << plain.max().transpose();
  // X up: x onto z, y onto -x, z onto -y
  const Eigen::AlignedBox3d x_up = bounds("xup.dae", "1", "X_UP");
  EXPECT_TRUE(x_up.min().isApprox(Eigen::Vector3d(-40, -20, 0), 1e-6)) << x_up.min().transpose();
  EXPECT_TRUE(x_up.max().isApprox(Eigen::Vector3d(0, 0, 100), 1e-6)) << x_up.max().transpose();
}

TEST(MeshFile, RefusesAColladaUnitOrUpAxisItCannotUse) {
  auto refusal = [](const std::string& unit, const std::string& up) {
    return testing::refusalOf([](const std::string& path) { readMeshFile(path); }, "bad.dae",
                              testing::colladaText(boxOfUnits(), unit, up, Eigen::Vector3d::Zero()));
  };
  EXPECT_NE(refusal("-1", "Z_UP").find("bad.dae:5: <unit meter>: -1: expected a positive number of metres per unit"),
            std::string::npos) << refusal("-1", "Z_UP");
  EXPECT_NE(refusal("0.01", "W_UP").find("bad.dae:6: <up_axis>: W_UP: expected X_UP, Y_UP or Z_UP"), std::string::npos)
      << refusal("0.01", "W_UP");
}

TEST(MeshFile, ReadsEveryObjectOfAnObjFileAndWeldsThem) {
  // two objects (a tetrahedron's faces split between them, as exporters write per material) and
  // a third far away: all are read, and the shared corners weld into one closed tetrahedron
  const std::string text =
      "o first\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\n"
      "o second\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 5 7 8\nf 6 7 8\n"
      "o third\nv 5 5 5\nv 6 5 5\nv 5 6 5\nf 9 10 11\n";
  const TriangleSoup mesh = readMeshFile(writeTempFile("objects.obj", text));
  EXPECT_EQ(mesh.triangles.size(), 5u);
  EXPECT_EQ(mesh.vertices.size(), 7u);
  TriangleSoup tetrahedron = mesh;
  tetrahedron.triangles.resize(4);  // the first two objects' faces, in the file's order
  EXPECT_EQ(testing::openEdges(tetrahedron), 0);
  int far = 0;
  for (const auto& t : mesh.triangles) far += mesh.vertices[t[0]].x() > 4.0;
  EXPECT_EQ(far, 1);
  EXPECT_EQ(boundsOf(mesh).max(), Eigen::Vector3d(6, 6, 5));
}

}  // namespace
}  // namespace glissade
