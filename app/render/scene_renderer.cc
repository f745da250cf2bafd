#include "render/scene_renderer.h"

#include <algorithm>
#include <cmath>

#include "glissade/geometry/collision_world.h"
#include "glissade/geometry/triangle_mesh.h"
#include "glissade/io/mesh_file.h"
#include "render/gpu_mesh.h"
#include "render/shader_program.h"

namespace glissade {
namespace {

// Lighting: a sky/ground hemisphere for soft ambient light, a warm key light and a cool fill.
constexpr const char* kLitVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_model;
uniform mat3 u_normal_matrix;
uniform mat4 u_view_proj;
out vec3 v_position_W;
out vec3 v_normal_W;
void main() {
  vec4 p_W = u_model * vec4(a_position, 1.0);
  v_position_W = p_W.xyz;
  v_normal_W = normalize(u_normal_matrix * a_normal);
  gl_Position = u_view_proj * p_W;
}
)";

constexpr const char* kLitFragment = R"(#version 330 core
in vec3 v_position_W;
in vec3 v_normal_W;
uniform vec4 u_rgba;
uniform vec3 u_eye_W;
uniform int u_flat;
out vec4 frag_rgba;
void main() {
  if (u_flat == 1) { frag_rgba = u_rgba; return; }
  vec3 n = normalize(v_normal_W);
  vec3 view = normalize(u_eye_W - v_position_W);
  if (dot(n, view) < 0.0) n = -n;  // inside faces of translucent shapes
  vec3 sky = vec3(0.80, 0.85, 0.95), ground = vec3(0.35, 0.32, 0.30);
  vec3 ambient = mix(ground, sky, 0.5 + 0.5 * n.z) * 0.45;
  vec3 key_dir = normalize(vec3(0.4, 0.3, 0.85));
  vec3 fill_dir = normalize(vec3(-0.6, -0.5, 0.3));
  float key = max(dot(n, key_dir), 0.0);
  float fill = max(dot(n, fill_dir), 0.0);
  float spec = pow(max(dot(n, normalize(key_dir + view)), 0.0), 48.0);
  vec3 colour = u_rgba.rgb * (ambient + 0.65 * key * vec3(1.0, 0.97, 0.92) +
                              0.25 * fill * vec3(0.85, 0.9, 1.0)) + 0.25 * spec;
  frag_rgba = vec4(colour, u_rgba.a);
}
)";

constexpr const char* kLineVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 2) in vec4 a_rgba;
uniform mat4 u_view_proj;
out vec4 v_rgba;
void main() {
  v_rgba = a_rgba;
  gl_Position = u_view_proj * vec4(a_position, 1.0);
}
)";

constexpr const char* kLineFragment = R"(#version 330 core
in vec4 v_rgba;
out vec4 frag_rgba;
void main() { frag_rgba = v_rgba; }
)";

// A cone of unit radius and height along z, base at z = 0 (arrow heads).
TriangleMesh coneMesh(int segments) {
  TriangleMesh mesh;
  const float slope = 1.0f / std::sqrt(2.0f);
  for (int i = 0; i < segments; ++i) {
    const float a0 = 2.0f * static_cast<float>(M_PI) * i / segments;
    const float a1 = 2.0f * static_cast<float>(M_PI) * (i + 1) / segments;
    const float am = 0.5f * (a0 + a1);
    const auto base = static_cast<std::uint32_t>(mesh.positions.size());
    // side
    mesh.positions.push_back({std::cos(a0), std::sin(a0), 0.0f});
    mesh.positions.push_back({std::cos(a1), std::sin(a1), 0.0f});
    mesh.positions.push_back({0.0f, 0.0f, 1.0f});
    mesh.normals.push_back({slope * std::cos(a0), slope * std::sin(a0), slope});
    mesh.normals.push_back({slope * std::cos(a1), slope * std::sin(a1), slope});
    mesh.normals.push_back({slope * std::cos(am), slope * std::sin(am), slope});
    // base
    mesh.positions.push_back({std::cos(a1), std::sin(a1), 0.0f});
    mesh.positions.push_back({std::cos(a0), std::sin(a0), 0.0f});
    mesh.positions.push_back({0.0f, 0.0f, 0.0f});
    for (int k = 0; k < 3; ++k) mesh.normals.push_back({0.0f, 0.0f, -1.0f});
    for (std::uint32_t k = 0; k < 6; ++k) mesh.indices.push_back(base + k);
  }
  return mesh;
}

Eigen::Matrix4f toFloat(const Eigen::Matrix4d& m) { return m.cast<float>(); }

// A scan's triangles with smooth normals (area-weighted face normals at each vertex).
TriangleMesh smoothMesh(const TriangleSoup& soup) {
  TriangleMesh mesh;
  std::vector<Eigen::Vector3d> normals(soup.vertices.size(), Eigen::Vector3d::Zero());
  for (const auto& t : soup.triangles) {
    const Eigen::Vector3d n = (soup.vertices[t[1]] - soup.vertices[t[0]])
                                  .cross(soup.vertices[t[2]] - soup.vertices[t[0]]);
    for (int k = 0; k < 3; ++k) normals[t[k]] += n;
  }
  for (std::size_t i = 0; i < soup.vertices.size(); ++i) {
    mesh.positions.push_back(soup.vertices[i].cast<float>());
    const double norm = normals[i].norm();
    mesh.normals.push_back(norm > 0 ? Eigen::Vector3f((normals[i] / norm).cast<float>())
                                    : Eigen::Vector3f::UnitZ());
  }
  for (const auto& t : soup.triangles) {
    for (int k = 0; k < 3; ++k) mesh.indices.push_back(static_cast<std::uint32_t>(t[k]));
  }
  return mesh;
}

// A transform whose z axis is along d (unit), scaled by (radius, radius, length).
Eigen::Matrix4d alongAxis(const Eigen::Vector3d& p_W, const Eigen::Vector3d& d_W, double radius,
                          double length) {
  const Eigen::Quaterniond R = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d_W);
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  M.block<3, 3>(0, 0) = R.toRotationMatrix() * Eigen::Vector3d(radius, radius, length).asDiagonal();
  M.block<3, 1>(0, 3) = p_W;
  return M;
}

// Red when touching or inside the activation distance, through yellow, to green when far.
Eigen::Vector4f distanceColour(double distance, double activation) {
  const double s = std::clamp(distance / std::max(4.0 * activation, 1e-6), 0.0, 1.0);
  if (distance <= activation) return {1.0f, 0.15f, 0.1f, 1.0f};
  return {static_cast<float>(std::min(1.0, 2.0 - 2.0 * s)),
          static_cast<float>(std::min(1.0, 0.3 + 1.4 * s)), 0.15f, 0.9f};
}

void addLine(std::vector<LineVertex>* out, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
             const Eigen::Vector4f& rgba) {
  out->push_back({a.cast<float>(), rgba});
  out->push_back({b.cast<float>(), rgba});
}

}  // namespace

SceneRenderer::SceneRenderer(const Scene& scene) : scene_(scene) {
  lit_ = std::make_unique<ShaderProgram>(kLitVertex, kLitFragment);
  lines_program_ = std::make_unique<ShaderProgram>(kLineVertex, kLineFragment);
  for (int i = 0; i < scene.robot.link_count(); ++i) {
    for (const CapsuleModel& c : scene.robot.links[i].capsules) {
      links_.push_back({i, std::make_unique<GpuMesh>(capsuleBetween(c.p_L_a, c.p_L_b, c.radius, 20))});
    }
  }
  for (const ObstacleModel& o : scene.obstacles) {
    obstacles_.push_back(std::make_unique<GpuMesh>(obstacleMesh(o, 32)));
  }
  for (const ProtectionZone& z : scene.zones) {
    zones_.push_back(std::make_unique<GpuMesh>(zoneMesh(z, 32)));
  }
  for (const std::string& mesh : scene.scan_meshes) {
    scans_.push_back(std::make_unique<GpuMesh>(smoothMesh(readMeshFile(mesh))));
  }
  floor_ = std::make_unique<GpuMesh>(boxMesh(Eigen::Vector3d(2.5, 2.5, 0.005)));
  sphere_ = std::make_unique<GpuMesh>(sphereMesh(1.0, 20));
  cylinder_ = std::make_unique<GpuMesh>(cylinderMesh(1.0, 1.0, 12));
  cone_ = std::make_unique<GpuMesh>(coneMesh(12));
  lines_ = std::make_unique<GpuLines>();

  // planar shadow onto z = 0.001 from a far light along l (homogeneous projection)
  const Eigen::Vector4d plane(0.0, 0.0, 1.0, -0.001);
  const Eigen::Vector4d light(0.4, 0.3, 0.85, 0.0);
  shadow_projection_ = plane.dot(light) * Eigen::Matrix4d::Identity() - light * plane.transpose();
}

SceneRenderer::~SceneRenderer() = default;

void SceneRenderer::drawLit(const GpuMesh& mesh, const Eigen::Matrix4d& X_W_M,
                            const Eigen::Vector4f& rgba) {
  const Eigen::Matrix4d M = shadow_pass_ ? Eigen::Matrix4d(shadow_projection_ * X_W_M) : X_W_M;
  lit_->set("u_model", toFloat(M));
  const Eigen::Matrix3d N = X_W_M.block<3, 3>(0, 0).inverse().transpose();
  lit_->set("u_normal_matrix", Eigen::Matrix3f(N.cast<float>()));
  lit_->set("u_rgba", rgba);
  mesh.draw();
}

void SceneRenderer::drawArrow(const Eigen::Vector3d& p_W_from, const Eigen::Vector3d& d_W,
                              double radius, const Eigen::Vector4f& rgba) {
  const double length = d_W.norm();
  if (length < 1e-4) return;
  const Eigen::Vector3d u = d_W / length;
  const double head = std::min(0.4 * length, 4.0 * radius);
  const double shaft = length - head;
  drawLit(*cylinder_, alongAxis(p_W_from + 0.5 * shaft * u, u, radius, shaft), rgba);
  drawLit(*cone_, alongAxis(p_W_from + shaft * u, u, 2.2 * radius, head), rgba);
}

void SceneRenderer::drawArm(const ViewSnapshot& snapshot, const Eigen::Vector4f* shadow_rgba) {
  for (const LinkPiece& piece : links_) {
    if (piece.link >= static_cast<int>(snapshot.X_W_L.size())) continue;
    const float shade = piece.link % 2 == 0 ? 0.78f : 0.62f;
    const Eigen::Vector4f rgba = shadow_rgba != nullptr
                                     ? *shadow_rgba
                                     : Eigen::Vector4f(shade, shade + 0.04f, shade + 0.1f, 1.0f);
    drawLit(*piece.mesh, snapshot.X_W_L[piece.link].matrix(), rgba);
  }
}

void SceneRenderer::draw(const ViewSnapshot& snapshot, const OrbitCamera& camera,
                         int framebuffer_width, int framebuffer_height, int view_x,
                         const RenderOptions& options) {
  // frame setup
  view_x = std::clamp(view_x, 0, framebuffer_width - 16);
  const int width = framebuffer_width - view_x;
  const int height = framebuffer_height;
  glViewport(0, 0, framebuffer_width, framebuffer_height);
  glClearColor(0.93f, 0.94f, 0.96f, 1.0f);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glViewport(view_x, 0, width, height);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  const double aspect = static_cast<double>(width) / std::max(height, 1);
  view_proj_ = toFloat(camera.projection(aspect) * camera.view());
  lit_->use();
  lit_->set("u_view_proj", view_proj_);
  lit_->set("u_eye_W", Eigen::Vector3f(camera.eye().cast<float>()));
  lit_->set("u_flat", 0);

  // floor and its grid
  Eigen::Matrix4d X_W_floor = Eigen::Matrix4d::Identity();
  X_W_floor(2, 3) = -0.005;
  drawLit(*floor_, X_W_floor, {0.86f, 0.86f, 0.84f, 1.0f});
  line_vertices_.clear();
  for (int i = -25; i <= 25; ++i) {
    const float a = i % 5 == 0 ? 0.35f : 0.15f;
    const Eigen::Vector4f grey(0.3f, 0.3f, 0.35f, a);
    addLine(&line_vertices_, {i * 0.1, -2.5, 0.0005}, {i * 0.1, 2.5, 0.0005}, grey);
    addLine(&line_vertices_, {-2.5, i * 0.1, 0.0005}, {2.5, i * 0.1, 0.0005}, grey);
  }
  lines_program_->use();
  lines_program_->set("u_view_proj", view_proj_);
  lines_->draw(line_vertices_);

  // the arm's shadow, each pixel darkened once (stencil)
  lit_->use();
  if (options.shadows && options.arm) {
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 0, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    glDepthMask(GL_FALSE);
    lit_->set("u_flat", 1);
    shadow_pass_ = true;
    const Eigen::Vector4f shadow(0.1f, 0.1f, 0.12f, 0.28f);
    drawArm(snapshot, &shadow);
    shadow_pass_ = false;
    lit_->set("u_flat", 0);
    glDepthMask(GL_TRUE);
    glDisable(GL_STENCIL_TEST);
  }

  // the arm, the raw scan and the targets, opaque
  if (options.arm) drawArm(snapshot, nullptr);
  if (options.scan_mesh) {
    for (const auto& scan : scans_) drawLit(*scan, Eigen::Matrix4d::Identity(), {0.75f, 0.72f, 0.66f, 1.0f});
  }
  for (int i = 0; i < static_cast<int>(scene_.task.size()); ++i) {
    const TaskTarget& target = scene_.task[i];
    Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
    M.block<3, 3>(0, 0) *= std::max(target.tolerance, 0.01);
    M.block<3, 1>(0, 3) = target.p_W;
    const Eigen::Vector4f rgba = i == snapshot.target ? Eigen::Vector4f(1.0f, 0.75f, 0.05f, 1.0f)
                                 : i < snapshot.target ? Eigen::Vector4f(0.45f, 0.75f, 0.45f, 1.0f)
                                                       : Eigen::Vector4f(0.6f, 0.6f, 0.65f, 1.0f);
    drawLit(*sphere_, M, rgba);
    if (target.has_orientation && i == snapshot.target) {
      const Eigen::Matrix3d R = target.R_W.toRotationMatrix();
      for (int k = 0; k < 3; ++k) {
        Eigen::Vector4f axis(k == 0, k == 1, k == 2, 1.0f);
        drawArrow(target.p_W, 0.08 * R.col(k), 0.003, axis);
      }
    }
  }

  // commands at the tool: the user's in blue, the executed one in red (linear parts solid,
  // angular parts as thinner arrows about their axis)
  if (options.command_arrows) {
    const Eigen::Vector3d p_W_E = snapshot.X_W_E.translation();
    drawArrow(p_W_E, options.arrow_gain * snapshot.V_W_user.head<3>(), 0.006,
              {0.15f, 0.35f, 0.95f, 1.0f});
    drawArrow(p_W_E, options.arrow_gain * snapshot.V_W_executed.head<3>(), 0.0045,
              {0.9f, 0.12f, 0.1f, 1.0f});
    drawArrow(p_W_E, 0.25 * options.arrow_gain * snapshot.V_W_user.tail<3>(), 0.003,
              {0.45f, 0.6f, 1.0f, 0.9f});
    drawArrow(p_W_E, 0.25 * options.arrow_gain * snapshot.V_W_executed.tail<3>(), 0.0025,
              {1.0f, 0.5f, 0.45f, 0.9f});
  }

  // overlays as lines: distances and active limitation normals
  line_vertices_.clear();
  if (options.distance_lines) {
    for (const DistanceLine& d : snapshot.distance_lines) {
      addLine(&line_vertices_, d.p_W_arm, d.p_W_obstacle,
              distanceColour(d.distance, d.activation_distance));
    }
  }
  if (options.limitation_normals) {
    const Eigen::Vector3d p_W_E = snapshot.X_W_E.translation();
    for (const Eigen::Vector3d& n : snapshot.active_normals) {
      addLine(&line_vertices_, p_W_E, p_W_E + 0.15 * n, {0.85f, 0.1f, 0.85f, 1.0f});
    }
  }
  lines_program_->use();
  glDisable(GL_DEPTH_TEST);  // overlays stay visible through translucent obstacles
  lines_->draw(line_vertices_);
  glEnable(GL_DEPTH_TEST);

  // translucent obstacles and zones, back to front, without writing depth
  lit_->use();
  struct Translucent {
    const GpuMesh* mesh;
    Eigen::Matrix4d X_W_M;
    Eigen::Vector4f rgba;
    double depth;
  };
  std::vector<Translucent> translucent;
  const Eigen::Vector3d p_W_eye = camera.eye();
  for (std::size_t i = 0; i < obstacles_.size() && i < snapshot.X_W_O.size(); ++i) {
    const ObstacleModel& o = scene_.obstacles[i];
    const Eigen::Vector4f rgba = o.is_protected ? Eigen::Vector4f(0.95f, 0.55f, 0.2f, 0.5f)
                                                : Eigen::Vector4f(0.55f, 0.55f, 0.6f, 0.5f);
    translucent.push_back({obstacles_[i].get(), snapshot.X_W_O[i].matrix(), rgba,
                           (snapshot.X_W_O[i].translation() - p_W_eye).norm()});
  }
  if (options.zones) {
    for (std::size_t i = 0; i < zones_.size(); ++i) {
      const bool occupied = i < snapshot.zone_occupied.size() && snapshot.zone_occupied[i];
      const Eigen::Vector4f rgba = occupied ? Eigen::Vector4f(0.2f, 0.8f, 0.4f, 0.28f)
                                            : Eigen::Vector4f(0.3f, 0.7f, 0.5f, 0.14f);
      translucent.push_back({zones_[i].get(), scene_.zones[i].X_W_Z.matrix(), rgba,
                             (scene_.zones[i].X_W_Z.translation() - p_W_eye).norm()});
    }
  }
  std::sort(translucent.begin(), translucent.end(),
            [](const Translucent& a, const Translucent& b) { return a.depth > b.depth; });
  glDepthMask(GL_FALSE);
  for (const Translucent& t : translucent) drawLit(*t.mesh, t.X_W_M, t.rgba);
  glDepthMask(GL_TRUE);
}

OrbitCamera defaultCamera(const Scene& scene) {
  // the base, the targets and the obstacles bound what matters
  Eigen::AlignedBox3d box(Eigen::Vector3d(-0.2, -0.2, 0.0), Eigen::Vector3d(0.2, 0.2, 0.4));
  for (const TaskTarget& t : scene.task) box.extend(t.p_W);
  for (const ObstacleModel& o : scene.obstacles) {
    if ((o.X_W_O.translation()).norm() < 3.0) box.extend(o.X_W_O.translation());
  }
  return framingCamera(box.center(), std::max(0.45, 0.6 * box.diagonal().norm()));
}

}  // namespace glissade
