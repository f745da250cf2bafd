#include "render/view_snapshot.h"

#include <limits>

namespace glissade {

void takeSnapshot(Simulation& sim, ViewSnapshot* out) {
  const SimulationStep& step = sim.last();
  TeleopController& controller = sim.controller();
  const KinematicsData& kinematics = controller.kinematics();
  const int task_dim = sim.scene().robot.task_dim();
  out->t = step.t;
  out->q = step.q;
  out->X_W_L.assign(kinematics.X_W_L.begin(), kinematics.X_W_L.end());
  out->X_W_E = step.X_W_E;
  out->X_W_O.clear();
  for (const ObstacleModel& o : sim.world().obstacles()) out->X_W_O.push_back(o.X_W_O);
  out->V_W_user.setZero();
  out->V_W_executed.setZero();
  out->V_W_user.head(task_dim) = step.v_user;
  out->V_W_executed.head(task_dim) = step.v_executed;

  // the nearest obstacle of each piece of arm geometry, however far (exact, every pair)
  const LimitationOptions& options = sim.controller().builder().options();
  const CollisionWorld& world = sim.world();
  const int pieces = options.geometry == ArmGeometry::kCapsules
                         ? static_cast<int>(world.capsules().size())
                         : static_cast<int>(sim.scene().robot.points.size());
  out->distance_lines.clear();
  for (int g = 0; g < pieces; ++g) {
    GeometryDistance nearest;
    nearest.distance = std::numeric_limits<double>::infinity();
    for (int o = 0; o < static_cast<int>(world.obstacles().size()); ++o) {
      if (!world.obstacles()[o].is_protected) continue;
      const GeometryDistance d = world.distance(options.geometry, g, o);
      if (d.distance < nearest.distance) nearest = d;
    }
    if (nearest.obstacle < 0) continue;
    out->distance_lines.push_back(
        {nearest.p_W_arm, nearest.p_W_obstacle, nearest.distance, options.activation_distance});
  }

  // the active limitations' linear parts
  const FilterOutput& filter = controller.result().filter;
  const LimitationSet& limitations = controller.limitations();
  out->active_normals.clear();
  for (int k = 0; k < filter.active_count; ++k) {
    const Limitation& l = limitations[filter.active[k]];
    const Eigen::Vector3d n = l.normal.head<3>();
    if (n.norm() > 1e-9) out->active_normals.push_back(n.normalized());
  }

  out->zone_occupied.clear();
  for (const ProtectionZone& z : sim.scene().zones) {
    out->zone_occupied.push_back(z.contains(step.X_W_E.translation()));
  }
  out->target = step.target;
  out->status = step.status;
  out->in_contact = step.in_contact;
}

}  // namespace glissade
