// The 3-D view drawn headless (the default context: EGL): each thesis scene gives a real image, the arm's pixels
// lie where the camera's projection puts the arm, and another pose gives another image.
#include "render/scene_renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <set>

#include "glissade/geometry/collision_world.h"
#include "glissade/scene/scene.h"
#include "glissade/scene/scene_scans.h"
#include "render/headless_context.h"

namespace glissade {
namespace {

constexpr int kRenderWidth = 320;
constexpr int kRenderHeight = 240;

// Draws `scene` at its start (one zero-command tick) with `options`.
std::vector<std::uint8_t> render(HeadlessContext& context, const Scene& scene,
                                 const RenderOptions& options) {
  SimulationOptions sim_options;
  sim_options.dynamics = Dynamics::kKinematic;
  Simulation sim(scene, sim_options);
  sim.step(VectorT::Zero(scene.robot.task_dim()));
  ViewSnapshot snapshot;
  takeSnapshot(sim, &snapshot);
  SceneRenderer renderer(scene);
  context.beginFrame();
  renderer.draw(snapshot, defaultCamera(scene), kRenderWidth, kRenderHeight, 0, options);
  std::vector<std::uint8_t> rgba;
  context.readPixels(&rgba);
  return rgba;
}

bool differs(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b, int pixel) {
  for (int c = 0; c < 3; ++c) {
    if (std::abs(int(a[4 * pixel + c]) - int(b[4 * pixel + c])) > 8) return true;
  }
  return false;
}

class SceneRendererTest : public ::testing::TestWithParam<std::string> {
 protected:
  static void SetUpTestSuite() { context_ = createHeadlessContext(kRenderWidth, kRenderHeight).release(); }
  static void TearDownTestSuite() {
    delete context_;
    context_ = nullptr;
  }
  static HeadlessContext* context_;
};
HeadlessContext* SceneRendererTest::context_ = nullptr;

TEST_P(SceneRendererTest, ArmPixelsAreWhereTheProjectionSaysAndOnlyThere) {
  const Scene scene = loadSceneWithScans(resolveScenePath(GetParam()));
  RenderOptions plain;
  plain.shadows = false;  // the shadow lies outside the arm's outline
  RenderOptions no_arm = plain;
  no_arm.arm = false;
  const std::vector<std::uint8_t> with_arm = render(*context_, scene, plain);
  const std::vector<std::uint8_t> without = render(*context_, scene, no_arm);
  ASSERT_EQ(with_arm.size(), static_cast<std::size_t>(kRenderWidth * kRenderHeight * 4));

  // a real image: many colours, not a cleared buffer
  std::set<std::uint32_t> colours;
  for (int p = 0; p < kRenderWidth * kRenderHeight; ++p) {
    colours.insert(with_arm[4 * p] << 16 | with_arm[4 * p + 1] << 8 | with_arm[4 * p + 2]);
  }
  EXPECT_GT(colours.size(), 200u);

  // the arm's outline, projected independently: every capsule's ends and middle
  KinematicsData kinematics(scene.robot);
  forwardKinematics(scene.robot, scene.q_start, &kinematics);
  const OrbitCamera camera = defaultCamera(scene);
  double lo_x = 1e9, lo_y = 1e9, hi_x = -1e9, hi_y = -1e9;
  int inside = 0, hits = 0;
  for (const ArmCapsule& c : armCapsules(scene.robot)) {
    const Eigen::Isometry3d& X_W_L = kinematics.X_W_L[c.link];
    for (double s : {0.0, 0.5, 1.0}) {
      const Eigen::Vector3d p_W = X_W_L * ((1 - s) * c.capsule.p_L_a + s * c.capsule.p_L_b);
      // the pixel radius of the capsule at that depth bounds the outline
      Eigen::Vector2d centre, rim;
      ASSERT_TRUE(projectToPixel(camera, kRenderWidth, kRenderHeight, p_W, &centre));
      const Eigen::Matrix4d V = camera.view();
      const Eigen::Vector3d right = V.block<1, 3>(0, 0).transpose();
      ASSERT_TRUE(projectToPixel(camera, kRenderWidth, kRenderHeight, p_W + c.capsule.radius * right, &rim));
      const double r = (rim - centre).norm() + 1.5;
      lo_x = std::min(lo_x, centre.x() - r);
      hi_x = std::max(hi_x, centre.x() + r);
      lo_y = std::min(lo_y, centre.y() - r);
      hi_y = std::max(hi_y, centre.y() + r);
      const int px = static_cast<int>(centre.x()), py = static_cast<int>(centre.y());
      if (px < 0 || py < 0 || px >= kRenderWidth || py >= kRenderHeight) continue;
      ++inside;
      if (differs(with_arm, without, py * kRenderWidth + px)) ++hits;
    }
  }
  ASSERT_GT(inside, 6);
  // the arm is drawn at (nearly) every projected point of its axis...
  EXPECT_GE(hits, inside - 1) << hits << " of " << inside;
  // ...and nowhere outside the projected outline
  int changed = 0, outside = 0;
  for (int y = 0; y < kRenderHeight; ++y) {
    for (int x = 0; x < kRenderWidth; ++x) {
      if (!differs(with_arm, without, y * kRenderWidth + x)) continue;
      ++changed;
      if (x < lo_x || x > hi_x || y < lo_y || y > hi_y) ++outside;
    }
  }
  EXPECT_GT(changed, 400);
  EXPECT_EQ(outside, 0);
}

TEST_P(SceneRendererTest, AnotherPoseGivesAnotherImage) {
  Scene scene = loadSceneWithScans(resolveScenePath(GetParam()));
  const std::vector<std::uint8_t> a = render(*context_, scene, RenderOptions{});
  const std::vector<std::uint8_t> again = render(*context_, scene, RenderOptions{});
  EXPECT_EQ(a, again);  // deterministic
  scene.q_start[1] += 0.35;
  const std::vector<std::uint8_t> b = render(*context_, scene, RenderOptions{});
  int changed = 0;
  for (int p = 0; p < kRenderWidth * kRenderHeight; ++p) changed += differs(a, b, p);
  EXPECT_GT(changed, 300);
}

// Every scene shipped in assets/scenes/ (the thesis's experiments among them).
std::vector<std::string> shippedScenes() {
  std::vector<std::string> names;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(GLISSADE_TEST_ASSET_DIR) + "/scenes")) {
    if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

TEST(SceneRendererScenes, TheThesisScenesAreAllShipped) {
  const std::vector<std::string> names = shippedScenes();
  for (const char* thesis : {"ch1-waypoints", "ch1-corridor", "ch3-zones", "ch3-partial"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), thesis), names.end()) << thesis;
  }
}

INSTANTIATE_TEST_SUITE_P(ThesisScenes, SceneRendererTest, ::testing::ValuesIn(shippedScenes()),
                         [](const auto& info) {
                           std::string name = info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

}  // namespace
}  // namespace glissade
