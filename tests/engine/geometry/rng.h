// A seeded random source of the geometry tests' sweeps: numbers, points, directions, poses.
#pragma once

#include <random>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace glissade::testing {

// Draws from one std::mt19937, so that a sweep is the same on every run.
class Rng {
 public:
  explicit Rng(unsigned seed) : gen_(seed) {}

  // Uniform in [lo, hi).
  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(gen_);
  }
  // Uniform in the box [-h, h].
  Eigen::Vector3d inBox(const Eigen::Vector3d& h) {
    return Eigen::Vector3d(uniform(-h.x(), h.x()), uniform(-h.y(), h.y()), uniform(-h.z(), h.z()));
  }
  // A uniformly random unit vector.
  Eigen::Vector3d unit() {
    std::normal_distribution<double> n;
    return Eigen::Vector3d(n(gen_), n(gen_), n(gen_)).normalized();
  }
  // A uniformly random rotation.
  Eigen::Matrix3d rotation() {
    std::normal_distribution<double> n;
    return Eigen::Quaterniond(n(gen_), n(gen_), n(gen_), n(gen_)).normalized().toRotationMatrix();
  }
  // A random rotation and a translation uniform in the cube of half side `extent`.
  Eigen::Isometry3d pose(double extent) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = rotation();
    X.translation() = inBox(Eigen::Vector3d::Constant(extent));
    return X;
  }
  bool coin() { return uniform(0, 1) < 0.5; }

 private:
  std::mt19937 gen_;
};

}  // namespace glissade::testing
