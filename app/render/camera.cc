#include "render/camera.h"

#include <algorithm>
#include <cmath>

namespace glissade {

Eigen::Vector3d OrbitCamera::eye() const {
  const Eigen::Vector3d dir(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw),
                            std::sin(pitch));
  return p_W_target + distance * dir;
}

Eigen::Matrix4d OrbitCamera::view() const {
  // camera axes: z back towards the eye, x to the right, y up
  const Eigen::Vector3d p_W_eye = eye();
  const Eigen::Vector3d z = (p_W_eye - p_W_target).normalized();
  const Eigen::Vector3d x = Eigen::Vector3d::UnitZ().cross(z).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix4d V = Eigen::Matrix4d::Identity();
  V.block<1, 3>(0, 0) = x.transpose();
  V.block<1, 3>(1, 0) = y.transpose();
  V.block<1, 3>(2, 0) = z.transpose();
  V(0, 3) = -x.dot(p_W_eye);
  V(1, 3) = -y.dot(p_W_eye);
  V(2, 3) = -z.dot(p_W_eye);
  return V;
}

Eigen::Matrix4d OrbitCamera::projection(double aspect) const {
  const double f = 1.0 / std::tan(0.5 * fov_y);
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P(0, 0) = f / aspect;
  P(1, 1) = f;
  P(2, 2) = (far_plane + near_plane) / (near_plane - far_plane);
  P(2, 3) = 2.0 * far_plane * near_plane / (near_plane - far_plane);
  P(3, 2) = -1.0;
  return P;
}

void OrbitCamera::orbit(double d_yaw, double d_pitch) {
  yaw = std::remainder(yaw + d_yaw, 2.0 * M_PI);
  const double limit = 85.0 * M_PI / 180.0;
  pitch = std::clamp(pitch + d_pitch, -limit, limit);
}

void OrbitCamera::pan(double right, double up) {
  const Eigen::Matrix4d V = view();
  const Eigen::Vector3d x = V.block<1, 3>(0, 0).transpose();
  const Eigen::Vector3d y = V.block<1, 3>(1, 0).transpose();
  p_W_target += distance * (right * x + up * y);
}

void OrbitCamera::zoom(double factor) {
  if (!(factor > 0.0) || !std::isfinite(factor)) return;
  distance = std::clamp(distance * factor, 0.1, 20.0);
}

OrbitCamera framingCamera(const Eigen::Vector3d& p_W_centre, double radius) {
  OrbitCamera camera;
  camera.p_W_target = p_W_centre;
  camera.distance = std::clamp(radius / std::sin(0.5 * camera.fov_y), 0.5, 20.0);
  return camera;
}

bool projectToPixel(const OrbitCamera& camera, int width, int height, const Eigen::Vector3d& p_W,
                    Eigen::Vector2d* pixel) {
  const Eigen::Vector4d clip = camera.projection(static_cast<double>(width) / height) *
                               camera.view() * p_W.homogeneous();
  if (clip.w() <= 1e-9) return false;
  const Eigen::Vector2d ndc = clip.head<2>() / clip.w();
  *pixel = Eigen::Vector2d(0.5 * (ndc.x() + 1.0) * width, 0.5 * (1.0 - ndc.y()) * height);
  return true;
}

}  // namespace glissade
