#include "study/experimenter_script.h"

#include "glissade/io/yaml_reader.h"

namespace glissade::study {

std::vector<ExperimenterAction> loadExperimenterScript(const std::string& path) {
  const YamlField file = YamlField::loadFile(path);
  file.expectKeys({"actions"});
  const YamlField root = file["actions"];
  if (!root.isSequence()) root.fail("a sequence of experimenter actions");
  std::vector<ExperimenterAction> actions;
  for (std::size_t i = 0; i < root.size(); ++i) {
    const YamlField f = root.at(i);
    if (!f.isMap()) f.fail("an action {trial, t, action, ...}");
    ExperimenterAction a;
    a.file = f.file();
    a.line = f.line();
    const YamlField trial = f["trial"];
    a.trial = trial.asInt();
    if (a.trial < 0) trial.fail("a trial ordinal >= 0");
    a.t = f["t"].asDoubleIn(0.0, 3600.0, "a time in [0, 3600] s");
    const YamlField action = f["action"];
    const std::string kind = action.asString();
    if (kind == "pause") {
      f.expectKeys({"trial", "t", "action", "for_s"});
      a.kind = ExperimenterActionKind::kPause;
      a.for_s = f["for_s"].asDoubleIn(0.0, 60.0, "a pause of [0, 60] s");
    } else if (kind == "abort" || kind == "repeat") {
      f.expectKeys({"trial", "t", "action", "reason"});
      a.kind = kind == "abort" ? ExperimenterActionKind::kAbort : ExperimenterActionKind::kRepeat;
      const YamlField reason = f["reason"];
      a.reason = reason.asString();
      if (a.reason.empty()) reason.fail("a reason (the record keeps why)");
    } else if (kind == "key") {
      f.expectKeys({"trial", "t", "action", "colour"});
      a.kind = ExperimenterActionKind::kKey;
      a.colour = f["colour"].asString();
    } else {
      action.fail("pause, abort, repeat or key");
    }
    actions.push_back(a);
  }
  return actions;
}

}  // namespace glissade::study
