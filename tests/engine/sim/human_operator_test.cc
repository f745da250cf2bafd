// The human-like operator against its own claims (glissade/sim/human_operator.h): one axis at
// a time for those who drive so, several for the stated share of people; the stick released
// for an axis switch and for a space toggle; rotation slower than translation by at least the
// stated factor; fewer command updates while the eyes are on Stroop words; trial and error
// when blocked; giving up; and nothing of the filter mode read (the same seed gives the same
// commands in every mode until the arm's trajectories differ).
#include "glissade/sim/human_operator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "glissade/scene/scene.h"
#include "glissade/sim/simulation.h"

namespace glissade {
namespace {

constexpr double kHumanTestPeriod = 0.002;  // 500 Hz, the studies' control rate [s]

// A tool that moves exactly as commanded (no robot, no filter): the twist integrated.
struct HumanTestTool {
  Eigen::Isometry3d X_W_E = Eigen::Isometry3d::Identity();

  void step(const VectorT& v, double dt) {
    X_W_E.translation() += v.head<3>() * dt;
    if (v.size() == 6) {
      const Eigen::Vector3d w = v.tail<3>();
      if (w.norm() > 0.0) {
        X_W_E.linear() = Eigen::AngleAxisd(w.norm() * dt, w.normalized()).toRotationMatrix() *
                         X_W_E.linear();
      }
    }
  }
};

// What a run of the operator on the free tool did.
struct HumanTestRun {
  std::vector<VectorT> commands;    // one per tick
  double done_at = -1.0;            // when the last target was reached [s]; -1: not
  int toggles = 0;
  int axis_switches = 0;
  long decisions = 0;
  std::vector<HumanActivity> activities;  // one per tick
};

// Runs `op` on the free tool from the identity pose for `duration`, the target advancing as
// each is reached. With `stroop_interval` > 0 a new word shows every that long. With `frozen`
// the tool never moves (an arm stopped by its limitations).
HumanTestRun runHumanOnFreeTool(HumanOperator& op, const HumanTask& task, double duration,
                                double stroop_interval = 0.0, bool frozen = false) {
  HumanTestRun run;
  HumanTestTool tool;
  int target = 0;
  const int n = static_cast<int>(duration / task.period);
  for (int k = 0; k < n; ++k) {
    const double t = k * task.period;
    while (target < static_cast<int>(task.targets.size()) &&
           task.targets[target].reachedBy(tool.X_W_E)) {
      ++target;
    }
    if (target == static_cast<int>(task.targets.size())) {
      run.done_at = t;
      break;
    }
    HumanObservation seen;
    seen.t = t;
    seen.X_W_E = tool.X_W_E;
    seen.target = target;
    seen.stroop_word = stroop_interval > 0.0 ? static_cast<int>(t / stroop_interval) : -1;
    const VectorT v = op.command(seen);
    run.commands.push_back(v);
    run.activities.push_back(op.activity());
    if (!frozen) tool.step(v, task.period);
  }
  run.toggles = op.toggles();
  run.axis_switches = op.axisSwitches();
  run.decisions = op.decisions();
  return run;
}

// A 6-D task of one target at `p_W` (and orientation `R_W` if given).
HumanTask humanTestTask(const Eigen::Vector3d& p_W, const Eigen::Quaterniond* R_W = nullptr) {
  HumanTask task;
  task.task_dim = 6;
  task.period = kHumanTestPeriod;
  TaskTarget target;
  target.name = "t";
  target.p_W = p_W;
  target.tolerance = 0.02;
  if (R_W) {
    target.has_orientation = true;
    target.R_W = *R_W;
    target.angle_tolerance = 0.05;
  }
  task.targets.push_back(target);
  return task;
}

int nonzeroComponents(const VectorT& v) {
  int n = 0;
  for (int i = 0; i < v.size(); ++i) n += v[i] != 0.0;
  return n;
}

TEST(HumanOperator, OneAxisAtATimeOnEveryTickAndSeveralForThoseWhoDo) {
  const Eigen::Quaterniond R(Eigen::AngleAxisd(0.6, Eigen::Vector3d(1, 2, 3).normalized()));
  const HumanTask task = humanTestTask(Eigen::Vector3d(0.2, -0.15, 0.1), &R);
  for (unsigned seed = 1; seed <= 5; ++seed) {
    HumanOperatorParameters one;
    HumanOperator op(task, one, seed);
    const HumanTestRun run = runHumanOnFreeTool(op, task, 120.0);
    ASSERT_GT(run.done_at, 0.0) << "seed " << seed;
    // the stated share for those who drive one axis at a time: every tick, no exception
    int moving = 0;
    for (const VectorT& v : run.commands) {
      EXPECT_LE(nonzeroComponents(v), 1);
      moving += nonzeroComponents(v) > 0;
    }
    EXPECT_GT(moving, 0);

    HumanOperatorParameters several;
    several.several_axes = true;
    HumanOperator op2(task, several, seed);
    const HumanTestRun run2 = runHumanOnFreeTool(op2, task, 120.0);
    ASSERT_GT(run2.done_at, 0.0) << "seed " << seed;
    int moving2 = 0, multi = 0;
    for (const VectorT& v : run2.commands) {
      moving2 += nonzeroComponents(v) > 0;
      multi += nonzeroComponents(v) > 1;
    }
    // driving several: most moving ticks move more than one axis, and no toggle is pressed
    EXPECT_GT(multi, moving2 / 2) << "seed " << seed;
    EXPECT_EQ(run2.toggles, 0);
  }
}

TEST(HumanOperator, PopulationDrivesSeveralAxesInItsStatedShare) {
  const HumanPopulation population;
  RandomEngine engine(7);
  const int people = 4000;
  int several = 0;
  for (int i = 0; i < people; ++i) {
    const double u = uniform01(engine);
    several += personOf(population, u, 0.5, 0.5, 0.5, 0.5).several_axes;
  }
  EXPECT_NEAR(static_cast<double>(several) / people, population.several_axes_share, 0.025);
}

TEST(HumanOperator, AnAxisSwitchAndAToggleReleaseTheStickForTheirCost) {
  // x then y: the stick is released between the last x tick and the first y tick
  const HumanOperatorParameters p;
  const HumanTask task = humanTestTask(Eigen::Vector3d(0.2, 0.15, 0.0));
  HumanOperator op(task, p, 3);
  const HumanTestRun run = runHumanOnFreeTool(op, task, 60.0);
  ASSERT_GT(run.done_at, 0.0);
  EXPECT_GE(run.axis_switches, 1);
  int last_x = -1, first_y = -1;
  for (int k = 0; k < static_cast<int>(run.commands.size()); ++k) {
    if (run.commands[k][0] != 0.0 && first_y < 0) last_x = k;
    if (run.commands[k][1] != 0.0 && first_y < 0) first_y = k;
  }
  ASSERT_GE(last_x, 0);
  ASSERT_GT(first_y, last_x);
  EXPECT_GE((first_y - last_x - 1) * kHumanTestPeriod, p.axis_switch_time - 1e-9);

  // translation then rotation: one toggle, the stick released for the toggle time
  const Eigen::Quaterniond R(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()));
  const HumanTask turn = humanTestTask(Eigen::Vector3d(0.1, 0.0, 0.0), &R);
  HumanOperator op2(turn, p, 3);
  const HumanTestRun run2 = runHumanOnFreeTool(op2, turn, 120.0);
  ASSERT_GT(run2.done_at, 0.0);
  EXPECT_GE(run2.toggles, 1);
  int last_v = -1, first_w = -1;
  for (int k = 0; k < static_cast<int>(run2.commands.size()); ++k) {
    const bool v = run2.commands[k].head<3>().norm() > 0.0;
    const bool w = run2.commands[k].tail<3>().norm() > 0.0;
    if (v && first_w < 0) last_v = k;
    if (w && first_w < 0) first_w = k;
  }
  ASSERT_GE(last_v, 0);
  ASSERT_GT(first_w, last_v);
  EXPECT_GE((first_w - last_v - 1) * kHumanTestPeriod, p.toggle_time - 1e-9);
}

TEST(HumanOperator, RotationIsSlowerThanTranslationByAtLeastItsStatedFactor) {
  // a translation and a rotation of the same full-deflection duration (2 s)
  const HumanOperatorParameters p;
  const double full_time = 2.0;
  const HumanTask move = humanTestTask(Eigen::Vector3d(full_time * p.max_linear_speed, 0.0, 0.0));
  const Eigen::Quaterniond R(
      Eigen::AngleAxisd(full_time * p.max_angular_speed, Eigen::Vector3d(1, 1, 0).normalized()));
  const HumanTask turn = humanTestTask(Eigen::Vector3d::Zero(), &R);
  double move_time = 0.0, turn_time = 0.0;
  const int seeds = 10;
  for (int seed = 1; seed <= seeds; ++seed) {
    HumanOperator a(move, p, seed);
    HumanOperator b(turn, p, seed);
    const HumanTestRun ra = runHumanOnFreeTool(a, move, 120.0);
    const HumanTestRun rb = runHumanOnFreeTool(b, turn, 120.0);
    ASSERT_GT(ra.done_at, 0.0);
    ASSERT_GT(rb.done_at, 0.0) << "seed " << seed;
    move_time += ra.done_at / seeds;
    turn_time += rb.done_at / seeds;
  }
  const double stated_factor = 1.0 / p.rotation_deflection;
  EXPECT_GE(turn_time, stated_factor * move_time) << move_time << " s against " << turn_time << " s";
}

TEST(HumanOperator, StroopWordsTakeTheEyesOffAndFewerCommandsAreUpdated) {
  // a target too far to reach in the run: the operator drives all along
  const HumanOperatorParameters p;
  const HumanTask task = humanTestTask(Eigen::Vector3d(20.0, 0.0, 0.0));
  HumanOperator full(task, p, 5);
  HumanOperator divided(task, p, 5);
  const HumanTestRun a = runHumanOnFreeTool(full, task, 40.0);
  const HumanTestRun b = runHumanOnFreeTool(divided, task, 40.0, 2.0);
  // a word every 2 s takes the eyes for glance_time: no decision then, one as they come back,
  // then one every decision period to the next word
  const double interval = 2.0;
  const double expected = std::ceil((interval - p.stroop_glance_time) / p.decision_period) *
                          p.decision_period / interval;
  EXPECT_LT(b.decisions, a.decisions);
  EXPECT_LE(static_cast<double>(b.decisions), expected * a.decisions + 2);
  int glancing = 0;
  for (HumanActivity x : b.activities) glancing += x == HumanActivity::kGlancing;
  EXPECT_NEAR(glancing * kHumanTestPeriod, 20 * p.stroop_glance_time, 0.1);
}

TEST(HumanOperator, BlockedItTriesAnotherAxisThenARotationAndGivesUpInTheEnd) {
  HumanOperatorParameters p;
  p.give_up_time = 30.0;
  const HumanTask task = humanTestTask(Eigen::Vector3d(0.3, 0.0, 0.0));
  HumanOperator op(task, p, 11);
  const HumanTestRun run = runHumanOnFreeTool(op, task, 40.0, 0.0, true);
  int detouring = 0, rotating = 0;
  for (std::size_t k = 0; k < run.commands.size(); ++k) {
    detouring += run.activities[k] == HumanActivity::kDetouring;
    if (run.activities[k] == HumanActivity::kDetouring && run.commands[k].tail<3>().norm() > 0.0) {
      ++rotating;
    }
  }
  EXPECT_GT(detouring, 0);
  EXPECT_GT(rotating, 0);   // every second detour of a 6-D task is a rotation
  EXPECT_GE(run.toggles, 2);  // to rotation and back
  // given up: nothing after give_up_time
  const std::size_t after = static_cast<std::size_t>(p.give_up_time / kHumanTestPeriod) + 1;
  ASSERT_GT(run.commands.size(), after);
  for (std::size_t k = after; k < run.commands.size(); ++k) {
    EXPECT_EQ(run.commands[k].norm(), 0.0);
  }
  EXPECT_EQ(run.activities.back(), HumanActivity::kGaveUp);
}

TEST(HumanOperator, ReadsNothingOfTheFilterModeSameCommandsUntilTheTrajectoriesDiffer) {
  const Scene scene = loadScene(std::string(GLISSADE_TEST_ASSET_DIR) + "/scenes/ch3-zones.yaml");
  const HumanTask task = humanTaskOf(scene);
  HumanOperatorParameters p;
  const std::size_t delay =
      static_cast<std::size_t>(std::lround(p.reaction_time / task.period));
  struct Trace {
    std::vector<Eigen::Isometry3d> seen;
    std::vector<VectorT> commands;
  };
  auto traceOf = [&](FilterMode mode) {
    SimulationOptions options;
    options.mode = mode;
    options.dynamics = Dynamics::kKinematic;
    Simulation sim(scene, options);
    HumanOperator op(task, p, 42);
    Trace trace;
    for (int k = 0; k < 4000; ++k) {
      const SimulationStep& before = sim.last();
      HumanObservation seen;
      seen.t = sim.time();
      seen.X_W_E = before.X_W_E;
      seen.target = before.target;
      trace.seen.push_back(before.X_W_E);
      trace.commands.push_back(op.command(seen));
      sim.step(trace.commands.back());
    }
    return trace;
  };
  const Trace reference = traceOf(FilterMode::kOff);
  int compared_moving = 0;
  for (FilterMode mode : {FilterMode::kStop, FilterMode::kVsd, FilterMode::kTrTr,
                          FilterMode::kTtRr, FilterMode::kQp}) {
    const Trace other = traceOf(mode);
    // the first tick whose observation differs
    std::size_t differ = 0;
    while (differ < reference.seen.size() &&
           reference.seen[differ].matrix() == other.seen[differ].matrix()) {
      ++differ;
    }
    // every command taken from identical observations is identical
    const std::size_t same = std::min(reference.commands.size(), differ + delay);
    for (std::size_t k = 0; k < same; ++k) {
      ASSERT_EQ(reference.commands[k], other.commands[k]) << "mode " << static_cast<int>(mode)
                                                          << " tick " << k;
      compared_moving += reference.commands[k].norm() > 0.0;
    }
  }
  // not vacuous: commands that move the arm were compared
  EXPECT_GT(compared_moving, 0);
}

}  // namespace
}  // namespace glissade
