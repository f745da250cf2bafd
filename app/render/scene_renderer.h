// The 3-D view: arm, obstacles, zones, targets, floor, and the shared-control overlays (the
// user's command in blue and the executed one in red at the tool, lines from the arm to the
// nearest obstacles coloured by distance, active limitation normals).
#pragma once

#include <memory>
#include <vector>

#include "render/camera.h"
#include "render/gpu_mesh.h"
#include "render/view_snapshot.h"

namespace glissade {

class ShaderProgram;

// What the view shows, switched from the panel.
struct RenderOptions {
  bool arm = true;                 // the arm itself
  bool shadows = true;             // the arm's shadow on the floor
  bool distance_lines = true;      // arm to nearest obstacle
  bool limitation_normals = true;  // active limitations at the tool
  bool command_arrows = true;      // user (blue) and executed (red) commands
  bool zones = true;               // protection zones
  bool scan_mesh = false;          // the raw scan behind scanned obstacles, under their hulls
  double arrow_gain = 1.5;         // arrow length per unit of speed [m per m/s, m per rad/s]

  bool operator==(const RenderOptions&) const = default;
};

// Draws one scene. Builds its GPU meshes once; needs a current GL 3.3 core context for its
// whole life. It draws into the currently bound framebuffer.
class SceneRenderer {
 public:
  explicit SceneRenderer(const Scene& scene);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Clears the framebuffer (framebuffer_width x framebuffer_height) and draws the view into
  // the columns [view_x, framebuffer_width) (a panel may cover the left ones) [px].
  void draw(const ViewSnapshot& snapshot, const OrbitCamera& camera, int framebuffer_width,
            int framebuffer_height, int view_x, const RenderOptions& options);

 private:
  struct LinkPiece {
    int link = 0;
    std::unique_ptr<GpuMesh> mesh;
  };
  void drawLit(const GpuMesh& mesh, const Eigen::Matrix4d& X_W_M, const Eigen::Vector4f& rgba);
  void drawArrow(const Eigen::Vector3d& p_W_from, const Eigen::Vector3d& d_W, double radius,
                 const Eigen::Vector4f& rgba);
  void drawArm(const ViewSnapshot& snapshot, const Eigen::Vector4f* shadow_rgba);

  const Scene& scene_;
  std::unique_ptr<ShaderProgram> lit_, lines_program_;
  std::vector<LinkPiece> links_;
  std::vector<std::unique_ptr<GpuMesh>> obstacles_, zones_;
  std::unique_ptr<GpuMesh> floor_, sphere_, cylinder_, cone_;
  std::vector<std::unique_ptr<GpuMesh>> scans_;  // the scene's cleaned scans, if it has any
  std::unique_ptr<GpuLines> lines_;
  std::vector<LineVertex> line_vertices_;
  Eigen::Matrix4f view_proj_ = Eigen::Matrix4f::Identity();
  Eigen::Matrix4d shadow_projection_ = Eigen::Matrix4d::Identity();
  bool shadow_pass_ = false;
};

// A camera that frames the robot's reach and the scene's obstacles and targets.
OrbitCamera defaultCamera(const Scene& scene);

}  // namespace glissade
