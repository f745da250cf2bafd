// Records trials of the simulator's control tick for the package test: the scene's robot, zones
// and tick settings, and every tick's inputs and outputs (trial_recording.h), with the synthetic
// operator driving and the arm under dynamics. Usage: record_trial OUT_DIR; writes one file per
// scene and mode and prints their names.
#include <cstdio>
#include <string>

#include "glissade/scene/scene.h"
#include "glissade/scene/scene_scans.h"
#include "glissade/sim/simulation.h"
#include "glissade/sim/synthetic_operator.h"
#include "trial_recording.h"

using namespace glissade;

namespace {

package::TrialRecording record(const std::string& scene_name, FilterMode mode, int ticks) {
  const Scene scene = loadSceneWithScans(resolveScenePath(scene_name));
  SimulationOptions options;
  options.mode = mode;
  Simulation sim(scene, options);
  SyntheticOperator op(scene, OperatorParameters{}, 7);
  package::TrialRecording r;
  r.scene = scene_name;
  r.robot = scene.robot;
  r.zones = sim.controller().controlTick().zones();
  r.config = sim.controller().controlTick().config();
  for (int k = 0; k < ticks; ++k) {
    package::RecordedTick t;
    t.q = sim.last().q;
    t.qd = sim.last().qd;
    t.v_user = op.command(sim.time(), sim.last().X_W_E, sim.last().target);
    sim.step(t.v_user);
    const TickResult& result = sim.controller().result();
    t.distances = sim.controller().distances();
    t.qd_sent = result.qd;
    t.v_filtered = result.filter.v_filtered;
    t.status = static_cast<int>(result.filter.status);
    t.active_count = result.filter.active_count;
    r.ticks.push_back(std::move(t));
  }
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: record_trial OUT_DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  struct Trial {
    const char* scene;
    FilterMode mode;
  };
  for (const Trial& trial : {Trial{"ch3-zones", FilterMode::kTrTr}, Trial{"ch3-zones", FilterMode::kTtRr},
                             Trial{"ch3-zones", FilterMode::kVsd}, Trial{"ch3-zones", FilterMode::kQp},
                             Trial{"ch3-zones", FilterMode::kStop}, Trial{"ch1-waypoints", FilterMode::kTrTr}}) {
    const std::string path = dir + "/" + trial.scene + "." + toString(trial.mode) + ".trial";
    package::writeRecording(path, record(trial.scene, trial.mode, 4000));
    std::printf("%s\n", path.c_str());
  }
  return 0;
}
