#include "glissade/io/mesh_file.h"

#include <assimp/cimport.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <memory>
#include <string_view>

#include <Eigen/Geometry>

#include "glissade/io/file_extension.h"
#include "glissade/io/input_error.h"
#include "glissade/io/off_mesh.h"
#include "glissade/io/ply_mesh.h"
#include "glissade/io/stl_mesh.h"
#include "glissade/io/weld_vertices.h"

namespace glissade {
namespace {

// What a COLLADA file's <asset> says of its frame: metres per unit and the up axis.
struct ColladaFrame {
  double metres_per_unit = 1.0;  // <unit meter="..."> [m per unit]
  Eigen::Matrix3d R_Z_file = Eigen::Matrix3d::Identity();  // the file's axes onto Z up
};

int lineAt(std::string_view text, std::size_t at) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + std::min(at, text.size()), '\n'));
}

// The frame of the COLLADA file `path` from its first <asset> (the document's own, which the
// schema puts first): <unit meter="M"/> (1 without it) and <up_axis> X_UP, Y_UP (the schema's
// default) or Z_UP, read here so that every assimp reads the file the same (assimp turns a
// file onto Y up and scales it by its unit in the root node, 5.4 optionally; that root
// transform is replaced by this one).
ColladaFrame readColladaFrame(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ColladaFrame frame;
  // Y up by default: the file's y onto z, its z (towards the viewer) onto -y
  const Eigen::Matrix3d kYUp = (Eigen::Matrix3d() << 1, 0, 0, 0, 0, -1, 0, 1, 0).finished();
  frame.R_Z_file = kYUp;
  const std::size_t asset = text.find("<asset");
  if (asset == std::string::npos) return frame;
  const std::size_t asset_end = std::min(text.find("</asset>", asset), text.size());
  const std::string_view block = std::string_view(text).substr(asset, asset_end - asset);

  const std::size_t unit = block.find("<unit");
  if (unit != std::string_view::npos) {
    const std::size_t tag_end = std::min(block.find('>', unit), block.size());
    const std::string_view tag = block.substr(unit, tag_end - unit);
    const std::size_t meter = tag.find("meter");
    const std::size_t open = meter == std::string_view::npos ? meter : tag.find_first_of("\"'", meter);
    if (open != std::string_view::npos) {
      const std::size_t close = tag.find(tag[open], open + 1);
      const std::string value(tag.substr(open + 1, close == std::string_view::npos ? 0 : close - open - 1));
      char* stop = nullptr;
      const double m = std::strtod(value.c_str(), &stop);
      if (value.empty() || *stop != '\0' || !std::isfinite(m) || !(m > 0.0)) {
        throw InputError(path, lineAt(text, asset + unit), "<unit meter>", value,
                         "a positive number of metres per unit");
      }
      frame.metres_per_unit = m;
    }
  }
  const std::size_t up = block.find("<up_axis>");
  if (up != std::string_view::npos) {
    const std::size_t from = up + 9;
    const std::size_t to = std::min(block.find('<', from), block.size());
    std::string_view axis = block.substr(from, to - from);
    while (!axis.empty() && std::isspace(static_cast<unsigned char>(axis.front()))) axis.remove_prefix(1);
    while (!axis.empty() && std::isspace(static_cast<unsigned char>(axis.back()))) axis.remove_suffix(1);
    if (axis == "Z_UP") {
      frame.R_Z_file.setIdentity();
    } else if (axis == "X_UP") {
      // x up, -y to the right: x onto z, y onto -x, z onto -y
      frame.R_Z_file << 0, -1, 0, 0, 0, -1, 1, 0, 0;
    } else if (axis != "Y_UP") {
      throw InputError(path, lineAt(text, asset + up), "<up_axis>", std::string(axis), "X_UP, Y_UP or Z_UP");
    }
  }
  return frame;
}

// A mesh welded (weld_vertices.h); points without faces (a cloud) as they are.
TriangleSoup welded(TriangleSoup soup) {
  return soup.triangles.empty() ? soup : weldVertices(soup);
}

}  // namespace

TriangleSoup readMeshFile(const std::string& path, bool allow_points_only) {
  const std::string ext = lowerExtension(path);
  // PLY and OFF are read by glissade, the same whatever assimp the system has (5.2 and 5.4 read
  // some files differently; 5.2 can hang on a malformed PLY header, and both allocate what a PLY
  // list count or an OFF header declares before reading it)
  if (ext == ".ply") return welded(readPlyMesh(path, allow_points_only));
  if (ext == ".off") return welded(readOffMesh(path, allow_points_only));
  // STL is a triangle soup: welded, it is the connected surface it describes
  if (ext == ".stl") return welded(readStlMesh(path));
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
  // COLLADA: the file's unit and up axis by glissade, not by the root transform of the
  // installed assimp (the hierarchy below it is the file's own)
  const bool collada = ext == ".dae";
  ColladaFrame frame;
  if (collada) {
    try {
      frame = readColladaFrame(path);
    } catch (...) {
      aiReleaseImport(scene);
      throw;
    }
    if (scene->mRootNode != nullptr) scene->mRootNode->mTransformation = aiMatrix4x4();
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
      if (collada) soup.vertices.back() = frame.R_Z_file * (frame.metres_per_unit * soup.vertices.back());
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
  // exporters split vertices along seams and between objects: welded, the surface is connected
  return welded(std::move(soup));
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
