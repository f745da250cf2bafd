#include "gui/panel_snapshot.h"

namespace glissade {

void takePanelSnapshot(Simulation& sim, PanelSnapshot* out) {
  TeleopController& controller = sim.controller();
  const SimulationStep& step = sim.last();
  const TickResult& result = controller.result();
  out->t = step.t;
  out->ticks = sim.ticks();
  out->mode = controller.mode();
  out->status = step.status;
  out->active.clear();
  for (int k = 0; k < result.filter.active_count; ++k) {
    const Limitation& l = controller.limitations()[result.filter.active[k]];
    out->active.push_back({l.source, l.index, l.other, l.distance});
  }
  out->limitations = controller.limitations().count;
  out->contacts = sim.contacts();
  out->contacts_unprotected = sim.contactsUnprotected();
  out->max_penetration = sim.maxPenetration();
  out->targets_reached = sim.targetsReached();
  out->targets_total = static_cast<int>(sim.scene().task.size());
  out->completed = sim.completed();
  out->completion_time = sim.completionTime();
  out->condition_number = result.condition_number;
  out->q = step.q;
  const RobotModel& robot = sim.scene().robot;
  out->singularity_distance.resize(robot.singularities.size());
  for (std::size_t k = 0; k < robot.singularities.size(); ++k) {
    out->singularity_distance[k] =
        singularityDistance(robot, controller.kinematics(), static_cast<int>(k));
  }
  out->min_clearance = step.min_clearance_protected;
  out->invalid_commands = controller.filter().invalidCommands();
  out->invalid_states = result.invalid_states;
}

}  // namespace glissade
