#include "glissade/io/mesh_file.h"

#include <assimp/cimport.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cstdio>
#include <memory>

#include "glissade/io/file_extension.h"
#include "glissade/io/input_error.h"
#include "glissade/io/off_mesh.h"
#include "glissade/io/ply_mesh.h"

namespace glissade {

TriangleSoup readMeshFile(const std::string& path, bool allow_points_only) {
  const std::string ext = lowerExtension(path);
  // PLY and OFF are read by glissade, the same whatever assimp the system has (5.2 and 5.4 read
  // some files differently; 5.2 can hang on a malformed PLY header, and both allocate what a PLY
  // list count or an OFF header declares before reading it)
  if (ext == ".ply") return readPlyMesh(path, allow_points_only);
  if (ext == ".off") return readOffMesh(path, allow_points_only);
  // the whole node hierarchy's transforms are applied (URDF meshes from COLLADA files carry them);
  // the importer's output is validated first, so that a malformed file (a face naming a vertex
  // that is not there) is refused there instead of tripping an assertion in a later step
  const aiScene* scene = aiImportFile(path.c_str(), aiProcess_ValidateDataStructure);
  if (scene == nullptr) {
    throw InputError(path, 0, "file", path,
                     std::string("a triangle mesh assimp can read (OBJ, STL, DAE): ") +
                         aiGetErrorString());
  }
  // a face without vertices passes assimp's validation but aborts its triangulation (found by
  // fuzz_mesh: tests/fuzz/regressions/mesh/ply-face-without-vertices)
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    for (unsigned f = 0; f < scene->mMeshes[m]->mNumFaces; ++f) {
      if (scene->mMeshes[m]->mFaces[f].mNumIndices == 0) {
        aiReleaseImport(scene);
        throw InputError(path, 0, "face " + std::to_string(f + 1), "no vertices", "a face of at least one vertex");
      }
    }
  }
  scene = aiApplyPostProcessing(scene, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                           aiProcess_SortByPType | aiProcess_PreTransformVertices);
  if (scene == nullptr) {
    throw InputError(path, 0, "file", path,
                     std::string("a triangle mesh assimp can read (OBJ, STL, DAE): ") +
                         aiGetErrorString());
  }
  TriangleSoup soup;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    const int base = static_cast<int>(soup.vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      soup.vertices.emplace_back(p.x, p.y, p.z);
      if (!soup.vertices.back().allFinite()) {
        // the values from our copy: `p` is assimp's, freed with the scene (found by fuzz_mesh on
        // assimp 5.4, which reads "inf80" as infinity: tests/fuzz/regressions/mesh/obj-infinite-vertex)
        const Eigen::Vector3d& bad = soup.vertices.back();
        const std::string value = std::to_string(bad.x()) + " " + std::to_string(bad.y()) + " " +
                                  std::to_string(bad.z());
        aiReleaseImport(scene);
        throw InputError(path, 0, "vertex " + std::to_string(soup.vertices.size()), value,
                         "finite coordinates");
      }
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines of a mixed file
      soup.triangles.push_back({base + static_cast<int>(face.mIndices[0]),
                                base + static_cast<int>(face.mIndices[1]),
                                base + static_cast<int>(face.mIndices[2])});
    }
  }
  aiReleaseImport(scene);
  if (soup.triangles.empty() && !allow_points_only) {
    throw InputError(path, 0, "file", std::to_string(soup.vertices.size()) + " points, no faces",
                     "a triangle mesh");
  }
  return soup;
}

void writeObjFile(const std::string& path, const TriangleSoup& mesh) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "w"), std::fclose);
  if (!file) throw InputError(path, 0, "--out", path, "a mesh file that can be written");
  std::fprintf(file.get(), "# the cleaned scan, in the robot's base frame [m] (glissade scan)\n");
  for (const Eigen::Vector3d& v : mesh.vertices) {
    std::fprintf(file.get(), "v %.9g %.9g %.9g\n", v.x(), v.y(), v.z());
  }
  for (const auto& t : mesh.triangles) {
    std::fprintf(file.get(), "f %d %d %d\n", t[0] + 1, t[1] + 1, t[2] + 1);
  }
  if (std::ferror(file.get())) throw InputError(path, 0, "--out", path, "a mesh file written whole");
}

}  // namespace glissade
