// Triangle meshes and line batches uploaded to the GPU.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <glad/gl.h>

#include "glissade/geometry/triangle_mesh.h"

namespace glissade {

// A static triangle mesh in a vertex array (attribute 0: position, 1: normal).
class GpuMesh {
 public:
  // Uploads `mesh`. Needs a current GL context for its whole life.
  explicit GpuMesh(const TriangleMesh& mesh);
  ~GpuMesh();
  GpuMesh(const GpuMesh&) = delete;
  GpuMesh& operator=(const GpuMesh&) = delete;

  // Draws every triangle with the current program.
  void draw() const;
  bool empty() const { return index_count_ == 0; }

 private:
  GLuint vao_ = 0, vbo_ = 0, ebo_ = 0;
  GLsizei index_count_ = 0;
};

// One coloured vertex of a line batch.
struct LineVertex {
  Eigen::Vector3f p_W;  // [m]
  Eigen::Vector4f rgba;
};

// A dynamic batch of line segments (attribute 0: position, 2: colour), re-uploaded per frame.
class GpuLines {
 public:
  GpuLines();
  ~GpuLines();
  GpuLines(const GpuLines&) = delete;
  GpuLines& operator=(const GpuLines&) = delete;

  // Uploads pairs of vertices (segment ends) and draws them with the current program.
  void draw(const std::vector<LineVertex>& vertices);

 private:
  GLuint vao_ = 0, vbo_ = 0;
  std::size_t capacity_ = 0;
};

}  // namespace glissade
