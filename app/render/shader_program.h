// A linked OpenGL shader program (vertex + fragment), with its uniforms looked up by name.
#pragma once

#include <string>

#include <Eigen/Core>
#include <glad/gl.h>

namespace glissade {

// Owns one GL program object. Needs a current GL 3.3 context for its whole life.
class ShaderProgram {
 public:
  // Compiles and links; throws std::runtime_error with the driver's log if either fails.
  ShaderProgram(const char* vertex_source, const char* fragment_source);
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  // Makes this the current program.
  void use() const;
  // Sets uniforms of the current program (unknown names are ignored, as GL does).
  void set(const char* name, const Eigen::Matrix4f& m) const;
  void set(const char* name, const Eigen::Matrix3f& m) const;
  void set(const char* name, const Eigen::Vector4f& v) const;
  void set(const char* name, const Eigen::Vector3f& v) const;
  void set(const char* name, float v) const;
  void set(const char* name, int v) const;

 private:
  GLuint program_ = 0;
};

}  // namespace glissade
