// The headless OpenGL context: EGL by default, OSMesa as the fallback, and both drawing the
// same frame (view and panel) pixel for pixel within a small tolerance.
#include "render/headless_context.h"

#include <gtest/gtest.h>

#include <string>

#include "cli/frame_recorder.h"
#include "glissade/io/input_error.h"
#include "glissade/scene/scene.h"
#include "glissade/scene/scene_scans.h"
#include "glissade/sim/simulation.h"

namespace glissade {
namespace {

constexpr int kFrameWidth = 480;
constexpr int kFrameHeight = 320;

// One frame (view and panel) of `scene_name` after 50 ticks of a fixed command, drawn by `gl`;
// the context is gone before it returns (one context at a time per process).
std::vector<std::uint8_t> frame(const std::string& scene_name, HeadlessGl gl,
                                std::string* backend) {
  const Scene scene = loadSceneWithScans(resolveScenePath(scene_name));
  SimulationOptions options;
  options.dynamics = Dynamics::kKinematic;
  Simulation sim(scene, options);
  VectorT v = VectorT::Zero(scene.robot.task_dim());
  v[0] = 0.05;
  for (int k = 0; k < 50; ++k) sim.step(v);
  FrameRecorder recorder(scene, kFrameWidth, kFrameHeight, true, gl);
  *backend = recorder.context().backendName();
  recorder.draw(sim);
  return recorder.pixels();
}

TEST(HeadlessContext, TheDefaultIsEgl) {
  const auto context = createHeadlessContext(64, 48);
  EXPECT_EQ(context->backendName().rfind("egl-", 0), 0u)
      << context->backendName() << ": EGL could not start: " << context->fallbackReason();
  EXPECT_TRUE(context->fallbackReason().empty());
  EXPECT_FALSE(context->renderer().empty());
  std::vector<std::uint8_t> rgba;
  context->beginFrame();
  context->readPixels(&rgba);
  EXPECT_EQ(rgba.size(), 64u * 48u * 4u);
}

TEST(HeadlessContext, EglAndOsmesaDrawTheSameFrame) {
  if (!osmesaBuiltIn()) {
    // a Mesa without OSMesa (25.1 and later): asking for it is a clear error, and EGL draws
    EXPECT_THROW(createHeadlessContext(64, 48, HeadlessGl::kOsmesa), std::runtime_error);
    return;
  }
  for (const std::string scene : {"ch3-zones", "ch1-corridor"}) {
    std::string egl_backend, osmesa_backend;
    const std::vector<std::uint8_t> egl = frame(scene, HeadlessGl::kEgl, &egl_backend);
    const std::vector<std::uint8_t> osmesa = frame(scene, HeadlessGl::kOsmesa, &osmesa_backend);
    EXPECT_EQ(egl_backend.rfind("egl-", 0), 0u) << egl_backend;
    EXPECT_EQ(osmesa_backend, "osmesa");
    ASSERT_EQ(egl.size(), osmesa.size());
    // a GPU and llvmpipe rasterise edges and blend slightly differently: a few pixels may
    // differ by more than a few levels, and the rest by at most that
    int far = 0, max_difference = 0;
    long sum = 0;
    for (std::size_t p = 0; p < egl.size() / 4; ++p) {
      int worst = 0;
      for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(int(egl[4 * p + c]) - int(osmesa[4 * p + c])));
      if (worst > 8) ++far;
      max_difference = std::max(max_difference, worst);
      sum += worst;
    }
    const int pixels = kFrameWidth * kFrameHeight;
    EXPECT_LE(far, pixels / 200) << scene << ": " << far << " pixels differ by more than 8 levels";
    EXPECT_LE(double(sum) / pixels, 1.0) << scene << ": mean difference " << double(sum) / pixels;
    // and the frames are frames: not both blank
    int lit = 0;
    for (std::size_t p = 0; p < egl.size() / 4; ++p) lit += egl[4 * p] + egl[4 * p + 1] + egl[4 * p + 2] > 60;
    EXPECT_GT(lit, pixels / 2) << scene;
    RecordProperty(scene + "_max_difference", max_difference);
  }
}

TEST(HeadlessContext, ParsesItsOptionAndRefusesOthers) {
  HeadlessGl gl = HeadlessGl::kAuto;
  EXPECT_TRUE(parseHeadlessGl("osmesa", &gl));
  EXPECT_EQ(gl, HeadlessGl::kOsmesa);
  EXPECT_TRUE(parseHeadlessGl("egl", &gl));
  EXPECT_EQ(gl, HeadlessGl::kEgl);
  EXPECT_FALSE(parseHeadlessGl("EGL", &gl));
  EXPECT_FALSE(parseHeadlessGl("", &gl));
  EXPECT_THROW(headlessGlOption("glx"), InputError);
}

}  // namespace
}  // namespace glissade
