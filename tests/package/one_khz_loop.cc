// The example of controllers/README.md: the sliding filter inside a robot's own 1 kHz loop,
// with the kinematics of glissade::kinematics and a floor the robot knows about. Exits 0 if the
// arm slides along the floor without entering it, 1 otherwise.
#include <cstdio>

#include <glissade/controllers/joint_velocity_solver.h>
#include <glissade/controllers/velocity_filter.h>
#include <glissade/kinematics/kinematics.h>

using namespace glissade;

int main() {
  // a 3-joint arm, described in code (a real robot would load its own description)
  RobotModel robot;
  robot.task_space = TaskSpace::kTranslation;
  for (int i = 0; i < 3; ++i) {
    JointModel j;
    j.q_min = -3.0;
    j.q_max = 3.0;
    j.qd_max = 2.0;
    robot.joints.push_back(j);
    robot.links.emplace_back();
  }
  robot.joints[0].X_parent_joint.translation() = Eigen::Vector3d(0, 0, 0.3);
  robot.joints[1].X_parent_joint = Eigen::Translation3d(0, 0, 0) * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX());
  robot.joints[2].X_parent_joint.translation() = Eigen::Vector3d(0.4, 0, 0);
  robot.X_Ln_E.translation() = Eigen::Vector3d(0.35, 0, 0);

  // set up once: period fixed, storage fixed
  const double period = 0.001;  // 1 kHz
  VelocityFilterConfig config;
  config.task_dim = 3;
  config.period = period;
  VelocityFilter filter(config);
  filter.setMode(FilterMode::kTrTr);
  DampedInverse inverse;
  JointLimits limits{VectorQ(3), VectorQ(3), VectorQ(3)};
  limits.q_min << -3, -3, -3;
  limits.q_max << 3, 3, 3;
  limits.qd_max << 2, 2, 2;
  JointVelocitySolver solver(limits, period);
  KinematicsData data(robot);
  MatrixTQ J;
  LimitationSet limitations;
  FilterOutput out;
  VectorQ q(3), qd(3);
  q << 0.3, -0.4, 1.2;

  const double floor_z = 0.05, activation = 0.02;
  double lowest = 1e9;
  for (int tick = 0; tick < 3000; ++tick) {
    // read the robot's state (here: the integrated model) and the operator's command
    forwardKinematics(robot, q, &data);
    endEffectorJacobian(robot, data, &J);
    inverse.compute(J);
    VectorT v_user(3);
    v_user << 0.1, 0.05, -0.2;  // forward and down, into the floor

    // the limitations this robot knows of: the floor under its end effector
    limitations.clear();
    const double z = data.X_W_E.translation().z();
    lowest = std::min(lowest, z - floor_z);
    if (z - floor_z < activation) {
      Matrix6Q J_p;
      pointJacobian(robot, data, 2, data.X_W_E.translation(), &J_p);
      const RowQ g = Eigen::Vector3d::UnitZ().transpose() * J_p.topRows<3>();  // n^T J_p
      Limitation l;
      l.distance = z - floor_z;
      l.activation_distance = activation;
      if (inverse.transfer(g, &l.normal)) limitations.add(l);
    }

    // filter and send
    filter.update(FilterInput{v_user, &limitations}, &out);
    solver.solve(J, inverse, q, out.v_filtered, &qd);
    q += qd * period;
  }
  forwardKinematics(robot, q, &data);
  const bool slid = data.X_W_E.translation().x() > 0.0 && out.status == FilterStatus::kSliding;
  std::printf("lowest clearance %.4f m, status %s\n", lowest, toString(out.status));
  return (lowest >= -1e-4 && slid) ? 0 : 1;
}
