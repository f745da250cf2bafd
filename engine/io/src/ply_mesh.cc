#include "glissade/io/ply_mesh.h"

#include <cmath>

#include "glissade/io/input_error.h"
#include "glissade/io/ply_header.h"

namespace glissade {
namespace {

// Where the mesh's values are: element and property indices (-1: none).
struct MeshLayout {
  int vertex = -1, x = -1, y = -1, z = -1;
  int face = -1, indices = -1;
};

MeshLayout layoutOf(const PlyHeader& header, const std::string& path) {
  MeshLayout l;
  for (std::size_t e = 0; e < header.elements.size(); ++e) {
    const PlyElement& element = header.elements[e];
    if (element.name == "vertex" && l.vertex < 0) {
      l.vertex = static_cast<int>(e);
      for (std::size_t p = 0; p < element.properties.size(); ++p) {
        const PlyProperty& property = element.properties[p];
        if (property.is_list) continue;
        if (property.name == "x") l.x = static_cast<int>(p);
        if (property.name == "y") l.y = static_cast<int>(p);
        if (property.name == "z") l.z = static_cast<int>(p);
      }
    } else if (element.name == "face" && l.face < 0) {
      l.face = static_cast<int>(e);
      for (std::size_t p = 0; p < element.properties.size(); ++p) {
        const PlyProperty& property = element.properties[p];
        if (property.is_list && (property.name == "vertex_indices" || property.name == "vertex_index")) {
          l.indices = static_cast<int>(p);
        }
      }
    }
  }
  if (l.vertex < 0) throw InputError(path, 0, "element vertex", "(missing)", "a PLY file with vertices");
  if (l.x < 0 || l.y < 0 || l.z < 0) {
    throw InputError(path, 0, "element vertex", "no property x, y or z", "scalar properties x, y and z");
  }
  if (l.face >= 0 && l.indices < 0 && header.elements[l.face].count > 0) {
    throw InputError(path, 0, "element face", "no vertex_indices list",
                     "a list property vertex_indices (or vertex_index) of the faces");
  }
  return l;
}

class MeshSink final : public PlyValueSink {
 public:
  explicit MeshSink(const std::string& path) : path_(path) {}

  void header(const PlyHeader& header) override { layout_ = layoutOf(header, path_); }

  void value(int element, std::int64_t k, int property, std::int64_t item, double v) override {
    if (element == layout_.vertex) {
      const int axis = property == layout_.x ? 0 : property == layout_.y ? 1 : property == layout_.z ? 2 : -1;
      if (axis < 0) return;
      // vertices come in order: grown as they are read, never from the header's count
      if (static_cast<std::size_t>(k) == soup_.vertices.size()) soup_.vertices.emplace_back(0.0, 0.0, 0.0);
      if (!std::isfinite(v)) {
        throw InputError(path_, 0, "vertex " + std::to_string(k + 1), std::to_string(v), "finite coordinates");
      }
      soup_.vertices[static_cast<std::size_t>(k)][axis] = v;
    } else if (element == layout_.face && property == layout_.indices) {
      if (item == 0) {  // a new face: the previous one is complete
        flush();
        return;
      }
      // the faces come after the vertices (the walk has read them all by then, or refused the file)
      if (!(v >= 0 && v < static_cast<double>(soup_.vertices.size())) || v != std::floor(v)) {
        throw InputError(path_, 0, "face " + std::to_string(k + 1) + " vertex " + std::to_string(item),
                         std::to_string(v), "a vertex index in 0.." + std::to_string(soup_.vertices.size() - 1));
      }
      polygon_.push_back(static_cast<int>(v));
    }
  }

  TriangleSoup finish() {
    flush();
    return std::move(soup_);
  }

 private:
  // the polygon read so far as a triangle fan; points and lines are left out
  void flush() {
    for (std::size_t i = 2; i < polygon_.size(); ++i) {
      soup_.triangles.push_back({polygon_[0], polygon_[i - 1], polygon_[i]});
    }
    polygon_.clear();
  }

  MeshLayout layout_;
  const std::string& path_;
  TriangleSoup soup_;
  std::vector<int> polygon_;
};

}  // namespace

TriangleSoup readPlyMesh(const std::string& path, bool allow_points_only) {
  // one pass: the header says where the mesh's values are, the walk hands them on
  MeshSink sink(path);
  checkPlyFile(path, &sink);
  TriangleSoup soup = sink.finish();
  if (soup.triangles.empty() && !allow_points_only) {
    throw InputError(path, 0, "file", std::to_string(soup.vertices.size()) + " points, no faces",
                     "a triangle mesh");
  }
  return soup;
}

}  // namespace glissade
