#include "cli/study_command.h"

#include <cstdio>
#include <filesystem>

#include "glissade/io/input_error.h"
#include "glissade/scene/robot_file.h"
#include "glissade/sim/operator_kind.h"
#include "study_gui/study_gui.h"
#include "cli/human_settings.h"
#include "cli/study_power.h"
#include "output/run_summary.h"
#include "stress/shard.h"
#include "study/protocol.h"
#include "study/synthetic_study.h"

namespace glissade {

std::string resolveProtocolPath(const std::string& name_or_path) {
  if (std::filesystem::is_regular_file(name_or_path)) return name_or_path;
  const std::string candidate = assetDirectory() + "/studies/" + name_or_path + ".yaml";
  if (std::filesystem::is_regular_file(candidate)) return candidate;
  throw InputError("protocol: " + name_or_path + ": expected a protocol file or a name in " +
                   assetDirectory() + "/studies/");
}

namespace {

// The operator model --operator names; InputError for any other name.
OperatorKind operatorKindOption(const std::string& name) {
  OperatorKind kind = OperatorKind::kPursuit;
  if (!parseOperatorKind(name, &kind)) {
    throw InputError("--operator: " + name + ": expected pursuit or human");
  }
  return kind;
}

}  // namespace

nlohmann::json runStudy(const StudyOptions& o) {
  const std::string protocol_path = resolveProtocolPath(o.protocol);
  if (o.synthetic < 0) {
    throw InputError("--synthetic: " + std::to_string(o.synthetic) + ": expected 1 to 1000 participants");
  }
  if (!o.shard.empty() && o.synthetic == 0) {
    throw InputError("--shard: " + o.shard + ": expected with --synthetic N (a batch to split)");
  }
  if (o.order_row < -1) {
    throw InputError("--order-row: " + std::to_string(o.order_row) + ": expected a row >= 0");
  }
  if (o.synthetic == 0) {
    if (o.participant.empty()) {
      throw InputError("study: expected --synthetic N (headless synthetic participants) or "
                       "--participant ID");
    }
    if (!o.operator_kind.empty() && operatorKindOption(o.operator_kind) != OperatorKind::kPursuit) {
      throw InputError("--operator: " + o.operator_kind +
                       ": expected pursuit with --participant (the app's study mode drives with "
                       "the pursuit operator; the human model runs with --synthetic)");
    }
    StudyGuiOptions g;
    g.protocol = protocol_path;
    g.db = o.db.empty() ? study::loadProtocol(protocol_path).name + ".sqlite" : o.db;
    g.participant = o.participant;
    g.order_row = o.order_row;
    g.seed = o.seed;
    g.decimation = o.decimation;
    g.kinematic = o.kinematic;
    g.timeout = o.timeout;
    g.mapping = o.mapping;
    g.controller_db = o.controller_db;
    g.synthetic_operator = o.synthetic_operator;
    g.experimenter_script = o.experimenter_script;
    g.virtual_gamepad = o.virtual_gamepad;
    g.width = o.width;
    g.height = o.height;
    g.vsync = o.vsync;
    g.msaa = o.msaa;
    g.screenshot = o.screenshot;
    g.experimenter_screenshot = o.experimenter_screenshot;
    g.screens = o.screens;
    if (o.db_max_pages < 0) {
      throw InputError("--db-max-pages: " + std::to_string(o.db_max_pages) + ": expected a number of pages >= 0");
    }
    g.db_max_pages = o.db_max_pages;
    return runStudyGui(g);
  }
  // with --synthetic, --operator names the model; given bare, it is the app's demo flag
  const bool operator_named = o.synthetic_operator && !o.operator_kind.empty();
  if ((o.synthetic_operator && !operator_named) || o.order_row >= 0 || !o.screenshot.empty() || !o.screens.empty() ||
      !o.experimenter_script.empty() || !o.virtual_gamepad.empty()) {
    throw InputError("--operator/--order-row/--screenshot/--screens/--experimenter-script/--virtual-gamepad: "
                     "expected with --participant, not --synthetic (with --synthetic, --operator "
                     "takes a model: pursuit or human)");
  }
  if (!o.participant.empty()) {
    throw InputError("--participant: " + o.participant + ": expected either it or --synthetic, not both");
  }
  study::SyntheticStudyOptions s;
  s.protocol = protocol_path;
  s.db = o.db.empty() ? study::loadProtocol(protocol_path).name + ".sqlite" : o.db;
  s.participants = o.synthetic;
  s.seed = o.seed;
  s.first_participant = o.first_participant;
  if (operator_named) s.operator_kind = operatorKindOption(o.operator_kind);
  applyHumanSettings(o.human, &s.population.nominal);
  if (!o.shard.empty()) {
    // the shard's participants: numbered as in the whole batch, so that their people, orders
    // and seeds are the whole batch's (glissade merge puts the shards' databases together)
    const ShardRange range = shardOption(o.shard, "--shard", o.synthetic, "--synthetic");
    s.first_participant = o.first_participant + range.begin;
    s.participants = range.end - range.begin;
  }
  s.sample_decimation = o.decimation;
  s.dynamics = o.kinematic ? Dynamics::kKinematic : Dynamics::kMultiBody;
  if (!(o.timeout > 0.0 && o.timeout <= 3600.0)) {
    throw InputError("--timeout: " + std::to_string(o.timeout) + ": expected (0, 3600] s");
  }
  s.trial_timeout = o.timeout;
  const study::SyntheticStudyResult r = study::runSyntheticStudy(
      s, [](const std::string& id) { std::fprintf(stderr, "glissade study: participant %s\n", id.c_str()); });
  return {{"protocol", protocol_path},
          {"db", s.db},
          {"operator", toString(s.operator_kind)},
          {"participants", r.participants},
          {"trials", r.trials},
          {"completed_trials", r.completed_trials},
          {"aborted_trials", r.aborted_trials},
          {"resumed_sessions", r.resumed_sessions},
          {"kept_trials", r.skipped_trials},
          {"skipped_participants", r.skipped_participants},
          {"simulated_s", r.simulated_seconds},
          {"wall_s", r.wall_seconds}};
}

std::string runStudyPowerCommand(const StudyOptions& o) {
  const std::string protocol_path = resolveProtocolPath(o.protocol);
  if (o.synthetic != 0 || !o.participant.empty() || !o.shard.empty()) {
    throw InputError("--power: expected without --synthetic, --participant and --shard (it runs "
                     "its own synthetic studies, sized by --participants)");
  }
  StudyPowerOptions p;
  p.protocol = protocol_path;
  p.directory = o.db.empty() ? study::loadProtocol(protocol_path).name + "-power" : o.db;
  p.participants = o.power_participants;
  p.seeds = o.power_seeds;
  p.first_seed = o.seed;
  if (!o.operator_kind.empty()) p.operator_kind = operatorKindOption(o.operator_kind);
  applyHumanSettings(o.human, &p.population.nominal);
  if (o.decimation < 1) {
    throw InputError("--decimation: " + std::to_string(o.decimation) + ": expected >= 1");
  }
  p.sample_decimation = o.decimation;
  p.dynamics = o.kinematic ? Dynamics::kKinematic : Dynamics::kMultiBody;
  if (!(o.timeout > 0.0 && o.timeout <= 3600.0)) {
    throw InputError("--timeout: " + std::to_string(o.timeout) + ": expected (0, 3600] s");
  }
  p.trial_timeout = o.timeout;
  const nlohmann::json result = runStudyPower(p);
  writeJson(p.directory + "/power.json", result);
  return studyPowerTable(result) + "written: " + p.directory + "/power.json\n";
}

}  // namespace glissade
