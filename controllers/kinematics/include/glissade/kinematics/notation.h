// Notation used throughout glissade (Drake-style monogram notation).
//
//   p_AB   position of point B measured from A, expressed in frame A        [m]
//   R_AB   orientation of frame B in frame A                                 [-]
//   X_AB   pose (rigid transform) of frame B in frame A                      [m, -]
//   V_AB   spatial velocity (twist) of B in A, stacked [linear; angular]     [m/s, rad/s]
//   J_WP   Jacobian of point P, world-aligned, rows [linear; angular]        [m/rad, -]
//
// Frames: W world (the robot base), L<i> the frame of link i (moved by joint i, its origin on
// joint i's axis, z along that axis), E the end effector (the tool flange), P a point on a link.
// All quantities are SI: metres, radians, seconds, kilograms, newtons.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace glissade {

// The largest number of joints a robot model may have.
inline constexpr int kMaxDof = 8;

// The largest task-space dimension: a full twist [vx vy vz wx wy wz].
inline constexpr int kMaxTaskDim = 6;

// A joint-space vector (size = dof) with inline storage: never allocates.
using VectorQ = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxDof, 1>;

// A task-space vector (size 3 for a translation-only robot, 6 for a full twist).
using VectorT = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxTaskDim, 1>;

// A task-space Jacobian (task dim x dof), inline storage.
using MatrixTQ = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor,
                               kMaxTaskDim, kMaxDof>;

// A joint-by-task matrix (dof x task dim), e.g. a pseudo-inverse.
using MatrixQT = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor,
                               kMaxDof, kMaxTaskDim>;

// A spatial (6 x dof) Jacobian, rows [linear; angular].
using Matrix6Q = Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, kMaxDof>;

// A row in joint space (1 x dof): the gradient of a scalar function of q.
using RowQ = Eigen::Matrix<double, 1, Eigen::Dynamic, Eigen::RowMajor, 1, kMaxDof>;

}  // namespace glissade
