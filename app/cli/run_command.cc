#include "cli/run_command.h"

#include <chrono>
#include <exception>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "cli/frame_recorder.h"
#include "cli/human_settings.h"
#include "glissade/io/command_script.h"
#include "glissade/io/input_error.h"
#include "glissade/scene/scene_scans.h"
#include "glissade/sim/human_operator.h"
#include "glissade/sim/operator_kind.h"
#include "glissade/sim/simulation.h"
#include "glissade/sim/synthetic_operator.h"
#include "output/run_summary.h"
#include "output/trace_writer.h"

namespace glissade {

nlohmann::json runScene(const RunOptions& options) {
  FilterMode mode;
  if (!parseFilterMode(options.mode.c_str(), &mode)) {
    throw InputError("--mode: " + options.mode + ": expected off, stop, vsd, tr-tr, tt-rr or qp");
  }
  if (options.out.empty()) throw InputError("--out: (missing): expected an output directory");
  if (options.duration < 0 || !std::isfinite(options.duration)) {
    throw InputError("--duration: " + std::to_string(options.duration) + ": expected a time >= 0 s");
  }
  if (options.render_every < 0) {
    throw InputError("--render-every: " + std::to_string(options.render_every) +
                     ": expected a number of ticks >= 1 (or 0: no frames)");
  }
  OperatorKind operator_kind = OperatorKind::kPursuit;
  if (!parseOperatorKind(options.operator_kind, &operator_kind)) {
    throw InputError("--operator: " + options.operator_kind + ": expected pursuit or human");
  }
  const HeadlessGl gl = headlessGlOption(options.gl);
  const Scene scene = loadSceneWithScans(resolveScenePath(options.scene));
  const bool use_operator = options.input == "operator";
  std::unique_ptr<CommandScript> script;
  if (!use_operator) {
    script = std::make_unique<CommandScript>(CommandScript::load(options.input, scene.robot.task_dim()));
  }
  makeDirectory(options.out);

  SimulationOptions sim_options;
  sim_options.mode = mode;
  sim_options.dynamics = options.kinematic ? Dynamics::kKinematic : Dynamics::kMultiBody;
  Simulation sim(scene, sim_options);
  OperatorParameters op_params;
  op_params.one_axis_at_a_time = options.one_axis;
  SyntheticOperator person(scene, op_params, options.seed);
  // the human model: the nominal person, told the task only
  HumanOperatorParameters human_params;
  applyHumanSettings(options.human, &human_params);
  HumanOperator human(humanTaskOf(scene), human_params, options.seed);
  const bool use_human = use_operator && operator_kind == OperatorKind::kHuman;
  const double duration = options.duration > 0 ? options.duration
                          : use_human            ? human_params.give_up_time
                          : use_operator         ? op_params.timeout
                                                 : script->endTime() + 1.0;
  TraceWriter trace(options.out + "/trace.csv", scene.robot);
  std::unique_ptr<FrameRecorder> recorder;
  if (options.render_every > 0) {
    makeDirectory(options.out + "/frames");
    recorder = std::make_unique<FrameRecorder>(scene, options.render_width,
                                               options.render_height, true, gl);
  }
  int frames = 0;
  auto render = [&] {
    char name[32];
    std::snprintf(name, sizeof name, "/frames/%07ld.png", sim.ticks());
    recorder->write(sim, options.out + name);
    ++frames;
  };

  const auto wall_start = std::chrono::steady_clock::now();
  if (recorder) render();
  while (sim.time() + 0.5 * sim.period() < duration) {
    const SimulationStep& before = sim.last();
    VectorT v;
    if (use_human) {
      HumanObservation seen;
      seen.t = before.t;
      seen.X_W_E = before.X_W_E;
      seen.target = before.target;
      v = human.command(seen);
    } else {
      v = use_operator ? person.command(before.t, before.X_W_E, before.target)
                       : script->at(before.t);
    }
    trace.write(sim.step(v), mode);
    if (recorder) {
      recorder->observe(sim);
      if (sim.ticks() % options.render_every == 0) render();
    }
    if (use_operator && sim.completed()) break;
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  // every row on disk, or the error that kept one off it, reported once the summary (which does
  // not come from the trace) is written
  std::exception_ptr trace_error;
  try {
    trace.close();
  } catch (const std::exception&) {
    trace_error = std::current_exception();
  }

  nlohmann::json summary = summarize(sim, wall);
  summary["seed"] = options.seed;
  summary["input"] = use_operator ? "operator" : options.input;
  if (use_human) summary["operator"] = "human";
  summary["dynamics"] = options.kinematic ? "kinematic" : "multibody";
  if (recorder) {
    summary["frames"] = frames;
    summary["gl"] = headlessGlJson(recorder->context());
  }
  writeJson(options.out + "/summary.json", summary);
  if (trace_error) std::rethrow_exception(trace_error);
  return summary;
}

std::string compareModes(const RunOptions& options) {
  makeDirectory(options.out);
  nlohmann::json all = nlohmann::json::object();
  std::ostringstream table;
  char line[256];
  std::snprintf(line, sizeof line, "%-6s  %-9s  %9s  %8s  %11s  %13s\n", "mode", "completed",
                "time [s]", "contacts", "unprotected", "min clear [m]");
  table << line;
  for (const char* mode : {"tr-tr", "tt-rr", "qp", "vsd", "stop", "off"}) {
    RunOptions one = options;
    one.mode = mode;
    one.out = options.out + "/" + mode;
    const nlohmann::json s = runScene(one);
    all[mode] = s;
    const std::string time = s["completion_time_s"].is_null()
                                 ? std::string("-")
                                 : std::to_string(s["completion_time_s"].get<double>()).substr(0, 6);
    const std::string clear = s["min_clearance_m"].is_null()
                                  ? std::string("-")
                                  : std::to_string(s["min_clearance_m"].get<double>()).substr(0, 7);
    std::snprintf(line, sizeof line, "%-6s  %-9s  %9s  %8d  %11d  %13s\n", mode,
                  s["completed"].get<bool>() ? "yes" : "no", time.c_str(),
                  s["contacts"].get<int>(), s["contacts_unprotected"].get<int>(), clear.c_str());
    table << line;
  }
  writeJson(options.out + "/compare.json", all);
  return table.str();
}

}  // namespace glissade
