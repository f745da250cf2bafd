#include "render/shader_program.h"

#include <stdexcept>

namespace glissade {
namespace {

GLuint compile(GLenum type, const char* source) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    char log[2048] = {0};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    glDeleteShader(shader);
    throw std::runtime_error(std::string("OpenGL shader compilation failed: ") + log);
  }
  return shader;
}

}  // namespace

ShaderProgram::ShaderProgram(const char* vertex_source, const char* fragment_source) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex_source);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment_source);
  program_ = glCreateProgram();
  glAttachShader(program_, vs);
  glAttachShader(program_, fs);
  glLinkProgram(program_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    char log[2048] = {0};
    glGetProgramInfoLog(program_, sizeof log, nullptr, log);
    glDeleteProgram(program_);
    throw std::runtime_error(std::string("OpenGL program link failed: ") + log);
  }
}

ShaderProgram::~ShaderProgram() {
  if (program_ != 0) glDeleteProgram(program_);
}

void ShaderProgram::use() const { glUseProgram(program_); }

void ShaderProgram::set(const char* name, const Eigen::Matrix4f& m) const {
  glUniformMatrix4fv(glGetUniformLocation(program_, name), 1, GL_FALSE, m.data());
}
void ShaderProgram::set(const char* name, const Eigen::Matrix3f& m) const {
  glUniformMatrix3fv(glGetUniformLocation(program_, name), 1, GL_FALSE, m.data());
}
void ShaderProgram::set(const char* name, const Eigen::Vector4f& v) const {
  glUniform4fv(glGetUniformLocation(program_, name), 1, v.data());
}
void ShaderProgram::set(const char* name, const Eigen::Vector3f& v) const {
  glUniform3fv(glGetUniformLocation(program_, name), 1, v.data());
}
void ShaderProgram::set(const char* name, float v) const {
  glUniform1f(glGetUniformLocation(program_, name), v);
}
void ShaderProgram::set(const char* name, int v) const {
  glUniform1i(glGetUniformLocation(program_, name), v);
}

}  // namespace glissade
