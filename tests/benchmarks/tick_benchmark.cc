// The control tick and its parts on the UR5 and the 3-DOF Jaco.
#include <benchmark/benchmark.h>

#include <random>

#include "glissade/scene/robot_file.h"
#include "glissade/sim/teleop_controller.h"

namespace glissade {
namespace {

RobotModel robot(const char* name) {
  return loadRobotFile(std::string(GLISSADE_BENCH_ASSET_DIR) + "/robots/" + name + ".yaml");
}

// A table and two boxes near the arm, plus `far` obstacles out of reach.
std::vector<ObstacleModel> scene(int far) {
  std::vector<ObstacleModel> obstacles;
  ObstacleModel table;
  table.name = "table";
  table.shape = ObstacleShape::kBox;
  table.half_extents = Eigen::Vector3d(0.6, 0.6, 0.02);
  table.X_W_O.translation() = Eigen::Vector3d(-0.4, 0.0, -0.03);
  obstacles.push_back(table);
  ObstacleModel box = table;
  box.name = "box";
  box.half_extents = Eigen::Vector3d(0.08, 0.08, 0.1);
  box.X_W_O.translation() = Eigen::Vector3d(-0.45, -0.2, 0.1);
  obstacles.push_back(box);
  ObstacleModel bottle;
  bottle.name = "bottle";
  bottle.shape = ObstacleShape::kCylinder;
  bottle.radius = 0.04;
  bottle.length = 0.25;
  bottle.X_W_O.translation() = Eigen::Vector3d(-0.5, 0.15, 0.125);
  obstacles.push_back(bottle);
  for (int i = 0; i < far; ++i) {
    ObstacleModel o = bottle;
    o.name = "far" + std::to_string(i);
    o.X_W_O.translation() = Eigen::Vector3d(5.0 + 0.3 * (i % 10), 5.0 + 0.3 * (i / 10), 0.5);
    obstacles.push_back(o);
  }
  return obstacles;
}

void tick(benchmark::State& state, const char* name, FilterMode mode, int far) {
  const RobotModel r = robot(name);
  CollisionWorld world(r, scene(far));
  TeleopConfig config;
  config.mode = mode;
  config.limitations.activation_distance = 0.1;
  TeleopController controller(r, &world, {}, config);
  VectorQ q(r.dof());
  if (r.dof() == 6) {
    q << 0.2, -1.2, 1.6, -1.5, -1.4, 0.0;
  } else {
    q << 0.5, 2.6, 2.0;
  }
  VectorT v = VectorT::Zero(r.task_dim());
  v[0] = -0.05;
  v[2] = -0.1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(controller.tick(q, v));
  }
  state.counters["limitations"] = controller.limitations().count;
}

BENCHMARK_CAPTURE(tick, ur5_tr_tr, "ur5", FilterMode::kTrTr, 0);
BENCHMARK_CAPTURE(tick, ur5_tr_tr_100_far, "ur5", FilterMode::kTrTr, 100);
BENCHMARK_CAPTURE(tick, ur5_tt_rr, "ur5", FilterMode::kTtRr, 0);
BENCHMARK_CAPTURE(tick, ur5_qp, "ur5", FilterMode::kQp, 0);
BENCHMARK_CAPTURE(tick, jaco3_tr_tr, "jaco3", FilterMode::kTrTr, 0);
BENCHMARK_CAPTURE(tick, jaco3_tr_tr_100_far, "jaco3", FilterMode::kTrTr, 100);

}  // namespace
}  // namespace glissade
