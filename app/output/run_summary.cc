#include "output/run_summary.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include "glissade/io/input_error.h"

namespace glissade {
namespace {

// JSON has no infinity: far clearances read as null.
nlohmann::json finiteOrNull(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

}  // namespace

nlohmann::json summarize(Simulation& sim, double wall_s) {
  const Scene& scene = sim.scene();
  nlohmann::json summary;
  summary["scene"] = scene.name;
  summary["robot"] = scene.robot.name;
  summary["mode"] = toString(sim.controller().mode());
  summary["completed"] = sim.completed();
  summary["completion_time_s"] = sim.completed() ? nlohmann::json(sim.completionTime())
                                                 : nlohmann::json(nullptr);
  summary["targets_reached"] = sim.targetsReached();
  summary["targets_total"] = scene.task.size();
  summary["target_times_s"] = sim.targetTimes();
  summary["contacts"] = sim.contacts();
  summary["contacts_unprotected"] = sim.contactsUnprotected();
  summary["max_penetration_m"] = sim.maxPenetration();
  summary["min_clearance_m"] = finiteOrNull(sim.minClearanceProtected());
  summary["ticks"] = sim.ticks();
  summary["control_period_s"] = sim.period();
  summary["simulated_time_s"] = sim.time();
  summary["realtime_factor"] = wall_s > 0 ? sim.time() / wall_s : 0.0;
  summary["invalid_commands"] = sim.controller().filter().invalidCommands();
  return summary;
}

void writeJson(const std::string& path, const nlohmann::json& j) {
  std::ofstream out(path);
  if (!out) throw InputError(path, 0, "--out", path, "a writable directory");
  out << j.dump(2) << "\n";
}

void makeDirectory(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    throw InputError("--out: " + dir + ": expected a directory that can be created (" +
                     ec.message() + ")");
  }
}

}  // namespace glissade
