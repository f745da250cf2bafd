#include "cli/replay_command.h"

#include <cmath>

#include <filesystem>
#include <memory>

#include "glissade/io/input_error.h"
#include "gui/gui_session.h"
#include "output/trace_writer.h"
#include "study/trial_replay.h"

namespace glissade {

nlohmann::json replay(const ReplayOptions& o) {
  if (o.exit_after != -1.0) {
    throw InputError("--exit-after: " + std::to_string(o.exit_after) + ": expected only with --gui");
  }
  if (!std::filesystem::is_regular_file(o.db)) {
    throw InputError(o.db, 0, "DB", o.db, "a study database (glissade study --db)");
  }
  std::unique_ptr<TraceWriter> trace;
  FilterMode mode = FilterMode::kTrTr;
  const study::ReplayResult r = study::replayTrial(o.db, o.trial, [&](const Simulation& sim, const SimulationStep& s) {
    if (o.out.empty()) return;
    if (!trace) {
      std::filesystem::create_directories(o.out);
      trace = std::make_unique<TraceWriter>(o.out + "/trace.csv", sim.scene().robot);
    }
    trace->write(s, mode);
  });
  if (trace) trace->close();
  return {{"trial", r.trial},
          {"ticks", r.ticks},
          {"identical", r.identical()},
          {"mismatched_ticks", r.mismatched_ticks},
          {"max_q_difference_rad", r.max_q_difference},
          {"max_v_difference", r.max_v_difference}};
}

int replayInGui(const ReplayOptions& o) {
  if (!std::filesystem::is_regular_file(o.db)) {
    throw InputError(o.db, 0, "DB", o.db, "a study database (glissade study --db)");
  }
  GuiOptions gui;
  gui.out = o.out;
  if (o.exit_after != -1.0 && !(o.exit_after > 0.0 && std::isfinite(o.exit_after))) {
    throw InputError("--exit-after: " + std::to_string(o.exit_after) + ": expected a time > 0 s");
  }
  // the trial's own scene, options and commands, from its record
  study::RecordedTrial trial = study::loadRecordedTrial(o.db, o.trial);
  // by default, the recorded trial's length
  gui.exit_after = o.exit_after > 0.0 ? o.exit_after
                                      : static_cast<double>(trial.commands.size()) * trial.setup.scene.period();
  return runGui(gui, GuiReplay{std::move(trial.setup.scene), trial.setup.options, std::move(trial.commands)});
}

}  // namespace glissade
