#include "cli/render_command.h"

#include <cmath>
#include <filesystem>

#include "cli/frame_recorder.h"
#include "glissade/io/input_error.h"
#include "glissade/scene/scene_scans.h"

namespace glissade {

std::string renderFrame(const RenderCommandOptions& options) {
  if (options.out.empty()) throw InputError("--out: (missing): expected a PNG file path");
  if (options.width < 16 || options.width > 8192) {
    throw InputError("--width: " + std::to_string(options.width) + ": expected 16..8192 px");
  }
  if (options.height < 16 || options.height > 8192) {
    throw InputError("--height: " + std::to_string(options.height) + ": expected 16..8192 px");
  }
  const HeadlessGl gl = headlessGlOption(options.gl);
  Scene scene = loadSceneWithScans(resolveScenePath(options.scene));
  if (!options.q.empty()) {
    const int dof = scene.robot.dof();
    if (static_cast<int>(options.q.size()) != dof) {
      throw InputError("--q: " + std::to_string(options.q.size()) + " values: expected " +
                       std::to_string(dof) + " joint positions for " + scene.robot.name);
    }
    VectorQ q(dof);
    for (int i = 0; i < dof; ++i) {
      if (!std::isfinite(options.q[i])) {
        throw InputError("--q: " + std::to_string(options.q[i]) + ": expected finite radians");
      }
      q[i] = options.q[i];
    }
    scene.q_start = q;
  }
  SimulationOptions sim_options;
  sim_options.dynamics = Dynamics::kKinematic;
  Simulation sim(scene, sim_options);
  sim.step(VectorT::Zero(scene.robot.task_dim()));  // one tick: distances and limitations
  const std::filesystem::path parent = std::filesystem::path(options.out).parent_path();
  if (!parent.empty() && !std::filesystem::is_directory(parent)) {
    throw InputError("--out: " + options.out + ": expected a path in an existing directory");
  }

  // draw the view (and the panel) off-screen, then write it
  FrameRecorder recorder(sim.scene(), options.width, options.height, options.panel, gl);
  recorder.view().scan_mesh = options.show_scan;
  recorder.write(sim, options.out);
  const HeadlessContext& context = recorder.context();
  return "glissade: wrote " + options.out + " (" + std::to_string(options.width) + "x" +
         std::to_string(options.height) + ", drawn by " + context.backendName() + ": " +
         context.renderer() +
         (context.fallbackReason().empty() ? ")"
                                           : "; EGL could not start: " + context.fallbackReason() + ")");
}

}  // namespace glissade
