// The orbit camera against an independent pinhole model built from yaw and pitch.
#include "render/camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace glissade {
namespace {

constexpr int kWidth = 640;
constexpr int kHeight = 480;

// The camera's frame written out from its angles: `back` from the target to the eye, `right`
// horizontal, `up` completing a right-handed frame (right x up = back).
struct Basis {
  Eigen::Vector3d right, up, back, eye;
};

Basis basisOf(const OrbitCamera& c) {
  Basis b;
  const double cy = std::cos(c.yaw), sy = std::sin(c.yaw);
  const double cp = std::cos(c.pitch), sp = std::sin(c.pitch);
  b.back = Eigen::Vector3d(cp * cy, cp * sy, sp);
  b.right = Eigen::Vector3d(-sy, cy, 0.0);
  b.up = Eigen::Vector3d(-sp * cy, -sp * sy, cp);
  b.eye = c.p_W_target + c.distance * b.back;
  return b;
}

// The pinhole projection of p_W: focal length 1 / tan(fov / 2) in units of half the height.
Eigen::Vector2d pinhole(const OrbitCamera& c, int width, int height, const Eigen::Vector3d& p_W) {
  const Basis b = basisOf(c);
  const Eigen::Vector3d r = p_W - b.eye;
  const double depth = -r.dot(b.back);
  const double f = 1.0 / std::tan(0.5 * c.fov_y);
  const double aspect = static_cast<double>(width) / height;
  const double x_ndc = f / aspect * r.dot(b.right) / depth;
  const double y_ndc = f * r.dot(b.up) / depth;
  return Eigen::Vector2d(0.5 * (x_ndc + 1.0) * width, 0.5 * (1.0 - y_ndc) * height);
}

// A random camera: anywhere, any yaw, pitch within the orbit's limits.
OrbitCamera randomCamera(std::mt19937* rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  OrbitCamera c;
  c.p_W_target = Eigen::Vector3d(unit(*rng), unit(*rng), 0.5 + 0.5 * unit(*rng));
  c.yaw = M_PI * unit(*rng);
  c.pitch = 1.4 * unit(*rng);
  c.distance = 1.5 + unit(*rng);
  c.fov_y = 0.75 + 0.4 * unit(*rng);
  return c;
}

TEST(OrbitCamera, TargetProjectsToTheViewportCentre) {
  std::mt19937 rng(42);
  for (int i = 0; i < 100; ++i) {
    const OrbitCamera c = randomCamera(&rng);
    Eigen::Vector2d pixel;
    ASSERT_TRUE(projectToPixel(c, kWidth, kHeight, c.p_W_target, &pixel));
    EXPECT_NEAR(pixel.x(), 0.5 * kWidth, 1e-9) << i;
    EXPECT_NEAR(pixel.y(), 0.5 * kHeight, 1e-9) << i;
  }
}

TEST(OrbitCamera, EyeIsAtDistanceFromTheTarget) {
  std::mt19937 rng(42);
  for (int i = 0; i < 100; ++i) {
    const OrbitCamera c = randomCamera(&rng);
    EXPECT_NEAR((c.eye() - c.p_W_target).norm(), c.distance, 1e-12) << i;
    EXPECT_NEAR((c.eye() - basisOf(c).eye).norm(), 0.0, 1e-12) << i;
  }
}

TEST(OrbitCamera, ViewIsARigidTransformFromTheEye) {
  std::mt19937 rng(42);
  for (int i = 0; i < 100; ++i) {
    const OrbitCamera c = randomCamera(&rng);
    const Eigen::Matrix4d V = c.view();
    const Eigen::Matrix3d R = V.topLeftCorner<3, 3>();
    EXPECT_NEAR((R * R.transpose() - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12) << i;
    EXPECT_NEAR(R.determinant(), 1.0, 1e-12) << i;
    EXPECT_EQ(V.row(3), Eigen::RowVector4d(0, 0, 0, 1)) << i;
    // the eye maps to the origin, the target onto -z at `distance`
    const Eigen::Vector4d eye_C = V * c.eye().homogeneous();
    EXPECT_NEAR(eye_C.head<3>().norm(), 0.0, 1e-12) << i;
    const Eigen::Vector4d target_C = V * c.p_W_target.homogeneous();
    EXPECT_NEAR(target_C.x(), 0.0, 1e-12) << i;
    EXPECT_NEAR(target_C.y(), 0.0, 1e-12) << i;
    EXPECT_NEAR(target_C.z(), -c.distance, 1e-12) << i;
    // world z up stays up on screen: the camera's y axis has a non-negative world z
    EXPECT_GE(R.row(1).z(), 0.0) << i;
  }
}

TEST(OrbitCamera, ProjectToPixelAgreesWithAPinholeModel) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> depth_of(0.05, 10.0);
  for (int i = 0; i < 1000; ++i) {
    const OrbitCamera c = randomCamera(&rng);
    const Basis b = basisOf(c);
    // a point in front of the eye, up to 1.5 times the field of view off the axis
    const double depth = depth_of(rng);
    const double half_h = depth * std::tan(0.5 * c.fov_y);
    const double half_w = half_h * kWidth / kHeight;
    const Eigen::Vector3d p_W = b.eye - depth * b.back + 1.5 * half_w * unit(rng) * b.right +
                                1.5 * half_h * unit(rng) * b.up;
    Eigen::Vector2d pixel;
    ASSERT_TRUE(projectToPixel(c, kWidth, kHeight, p_W, &pixel)) << i;
    const Eigen::Vector2d expected = pinhole(c, kWidth, kHeight, p_W);
    EXPECT_NEAR(pixel.x(), expected.x(), 1e-6) << i;
    EXPECT_NEAR(pixel.y(), expected.y(), 1e-6) << i;
  }
}

TEST(OrbitCamera, PixelAxesPointRightAndDown) {
  const OrbitCamera c;
  const Basis b = basisOf(c);
  Eigen::Vector2d centre, right, up;
  ASSERT_TRUE(projectToPixel(c, kWidth, kHeight, c.p_W_target, &centre));
  ASSERT_TRUE(projectToPixel(c, kWidth, kHeight, c.p_W_target + 0.1 * b.right, &right));
  ASSERT_TRUE(projectToPixel(c, kWidth, kHeight, c.p_W_target + 0.1 * b.up, &up));
  EXPECT_GT(right.x(), centre.x());
  EXPECT_NEAR(right.y(), centre.y(), 1e-9);
  EXPECT_LT(up.y(), centre.y());  // y grows downwards
  EXPECT_NEAR(up.x(), centre.x(), 1e-9);
}

TEST(OrbitCamera, PointsBehindTheEyeDoNotProject) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> depth_of(0.01, 10.0);
  for (int i = 0; i < 1000; ++i) {
    const OrbitCamera c = randomCamera(&rng);
    const Basis b = basisOf(c);
    const Eigen::Vector3d p_W =
        b.eye + depth_of(rng) * b.back + unit(rng) * b.right + unit(rng) * b.up;
    Eigen::Vector2d pixel(-7.0, -7.0);
    EXPECT_FALSE(projectToPixel(c, kWidth, kHeight, p_W, &pixel)) << i;
  }
  // the eye itself is not in front of itself
  const OrbitCamera c;
  Eigen::Vector2d pixel;
  EXPECT_FALSE(projectToPixel(c, kWidth, kHeight, c.eye(), &pixel));
}

TEST(OrbitCamera, OrbitClampsPitchAndWrapsYaw) {
  const double limit = 85.0 * M_PI / 180.0;
  OrbitCamera c;
  c.orbit(0.0, 10.0);
  EXPECT_NEAR(c.pitch, limit, 1e-12);
  c.orbit(0.0, 0.5);
  EXPECT_NEAR(c.pitch, limit, 1e-12);
  c.orbit(0.0, -20.0);
  EXPECT_NEAR(c.pitch, -limit, 1e-12);
  c.orbit(0.0, 0.3);
  EXPECT_NEAR(c.pitch, -limit + 0.3, 1e-12);
  // yaw turns freely but stays a principal angle
  c.yaw = 0.0;
  for (int i = 0; i < 100; ++i) c.orbit(0.5, 0.0);
  EXPECT_LE(std::abs(c.yaw), M_PI + 1e-12);
  EXPECT_NEAR(std::remainder(c.yaw - 50.0, 2.0 * M_PI), 0.0, 1e-9);
  // the eye stays at `distance` whatever the turns
  EXPECT_NEAR((c.eye() - c.p_W_target).norm(), c.distance, 1e-12);
}

TEST(OrbitCamera, ZoomClampsTheDistance) {
  OrbitCamera c;
  c.distance = 2.0;
  c.zoom(0.5);
  EXPECT_NEAR(c.distance, 1.0, 1e-12);
  c.zoom(1e6);
  EXPECT_EQ(c.distance, 20.0);
  c.zoom(1e-9);
  EXPECT_EQ(c.distance, 0.1);
  // a factor that is not a positive number leaves the camera alone
  c.distance = 3.0;
  c.zoom(0.0);
  c.zoom(-2.0);
  c.zoom(std::nan(""));
  c.zoom(INFINITY);
  EXPECT_EQ(c.distance, 3.0);
}

TEST(OrbitCamera, PanMovesTheTargetAcrossTheView) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < 100; ++i) {
    OrbitCamera c = randomCamera(&rng);
    const Eigen::Vector3d target = c.p_W_target;
    const Eigen::Vector3d direction = (c.p_W_target - c.eye()).normalized();
    const double right = 0.2 * unit(rng), up = 0.2 * unit(rng);
    c.pan(right, up);
    const Eigen::Vector3d moved = c.p_W_target - target;
    // the target moved in the view plane by the fraction of the distance asked for
    EXPECT_NEAR(moved.norm(), c.distance * std::hypot(right, up), 1e-12) << i;
    EXPECT_NEAR(moved.dot(direction), 0.0, 1e-12) << i;
    const Basis b = basisOf(c);
    EXPECT_NEAR(moved.dot(b.right), c.distance * right, 1e-12) << i;
    EXPECT_NEAR(moved.dot(b.up), c.distance * up, 1e-12) << i;
    // and the camera still looks the same way
    const Eigen::Vector3d after = (c.p_W_target - c.eye()).normalized();
    EXPECT_NEAR((after - direction).norm(), 0.0, 1e-12) << i;
  }
}

TEST(FramingCamera, TheRegionFitsTheViewport) {
  // a sphere of `radius` about the centre projects inside the frame (aspect >= 1)
  std::mt19937 rng(42);
  std::normal_distribution<double> normal;
  const Eigen::Vector3d centre(0.3, -0.2, 0.4);
  const double radius = 0.5;
  const OrbitCamera c = framingCamera(centre, radius);
  EXPECT_EQ(c.p_W_target, centre);
  EXPECT_NEAR(c.distance, radius / std::sin(0.5 * c.fov_y), 1e-12);
  double top = kHeight, bottom = 0.0;
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector3d n(normal(rng), normal(rng), normal(rng));
    Eigen::Vector2d pixel;
    ASSERT_TRUE(projectToPixel(c, kWidth, kHeight, centre + radius * n.normalized(), &pixel));
    EXPECT_GE(pixel.x(), -1e-6) << i;
    EXPECT_LE(pixel.x(), kWidth + 1e-6) << i;
    EXPECT_GE(pixel.y(), -1e-6) << i;
    EXPECT_LE(pixel.y(), kHeight + 1e-6) << i;
    top = std::min(top, pixel.y());
    bottom = std::max(bottom, pixel.y());
  }
  // and fills most of its height
  EXPECT_LT(top, 0.1 * kHeight);
  EXPECT_GT(bottom, 0.9 * kHeight);
}

TEST(FramingCamera, DistanceIsClamped) {
  EXPECT_EQ(framingCamera(Eigen::Vector3d::Zero(), 1e-3).distance, 0.5);
  EXPECT_EQ(framingCamera(Eigen::Vector3d::Zero(), 100.0).distance, 20.0);
}

}  // namespace
}  // namespace glissade
