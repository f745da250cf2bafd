// The orbit camera of the 3-D view: it turns about a target point, z up, with a perspective lens.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace glissade {

// An orbit camera: the eye sits at `distance` from `p_W_target`, at azimuth `yaw` about world z
// and elevation `pitch` above the xy plane.
struct OrbitCamera {
  Eigen::Vector3d p_W_target = Eigen::Vector3d(0.0, 0.0, 0.35);  // point looked at [m]
  double yaw = 0.7;          // azimuth of the eye about z, from +x [rad]
  double pitch = 0.45;       // elevation of the eye [rad]
  double distance = 2.0;     // eye to target [m]
  double fov_y = 0.75;       // vertical field of view [rad]
  double near_plane = 0.02;  // [m]
  double far_plane = 50.0;   // [m]

  // Position of the eye in the world [m].
  Eigen::Vector3d eye() const;
  // The view matrix: world to camera coordinates (OpenGL convention, looking down -z).
  Eigen::Matrix4d view() const;
  // The projection matrix for a viewport of aspect ratio width / height.
  Eigen::Matrix4d projection(double aspect) const;

  // Turns the eye about the target by the given angles [rad]; pitch stays within +-85 deg.
  void orbit(double d_yaw, double d_pitch);
  // Moves the target in the view plane by a fraction of the distance (right, up) [-].
  void pan(double right, double up);
  // Multiplies the distance by `factor` (kept within [0.1, 20] m).
  void zoom(double factor);
};

// The default camera for a scene whose interesting region is centred at p_W_centre with the
// given radius [m].
OrbitCamera framingCamera(const Eigen::Vector3d& p_W_centre, double radius);

// Projects p_W to pixel coordinates (x right, y down, origin top-left) of a width x height
// viewport; returns false if the point is behind the eye.
bool projectToPixel(const OrbitCamera& camera, int width, int height, const Eigen::Vector3d& p_W,
                    Eigen::Vector2d* pixel);

}  // namespace glissade
