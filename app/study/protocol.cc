#include "study/protocol.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <set>

#include "glissade/io/input_error.h"
#include "glissade/io/yaml_reader.h"
#include "glissade/scene/robot_file.h"
#include "glissade/scene/scene.h"
#include "glissade/scene/scene_scans.h"
#include "study/stroop_palette.h"

namespace glissade::study {
namespace {

// A non-empty string of letters, digits, '_', '-' and '.' (names key the results).
std::string readName(const YamlField& f) {
  const std::string s = f.asString();
  bool ok = !s.empty();
  for (char c : s) {
    ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.');
  }
  if (!ok) f.fail("a name of letters, digits, '_', '-' and '.'");
  return s;
}

// A string with something in it other than blanks (what a participant reads).
std::string readText(const YamlField& f) {
  const std::string s = f.asString();
  if (s.find_first_not_of(" \t\r\n") == std::string::npos) f.fail("a non-empty text");
  return s;
}

// An integer within [lo, hi].
int readIntIn(const YamlField& f, int lo, int hi, const std::string& expected) {
  const int v = f.asInt();
  if (v < lo || v > hi) f.fail(expected);
  return v;
}

// A seed: a decimal integer in [0, 2^64 - 1].
std::uint64_t readSeed(const YamlField& f) {
  const std::string s = f.isScalar() ? f.asString() : "";
  std::uint64_t v = 0;
  const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || error != std::errc() || end != s.data() + s.size()) {
    f.fail("an integer seed in [0, 2^64 - 1]");
  }
  return v;
}

// Rejects `value` if an earlier entry used it; `what` names the entries in the message.
void expectUnique(const YamlField& f, const std::string& value, std::set<std::string>* seen,
                  const std::string& what) {
  if (!seen->insert(value).second) f.fail("a " + what + " not used earlier in the list");
}

// The scene of a task: a file relative to the protocol's directory (or absolute), else a name
// in assets/scenes/. A path relative to the working directory is not looked up, so that a
// protocol means the same wherever it is run from.
std::string resolveTaskScene(const YamlField& f) {
  const std::string value = f.asString();
  const std::filesystem::path written(value);
  const std::filesystem::path dir = std::filesystem::path(f.file()).parent_path();
  const std::string beside = written.is_absolute() ? value : (dir / written).string();
  if (!value.empty() && isFile(beside)) return beside;
  if (!value.empty() && value.find('/') == std::string::npos && !written.has_extension()) {
    const std::string named = assetDirectory() + "/scenes/" + value + ".yaml";
    if (isFile(named)) return named;
  }
  f.fail("a scene name in " + assetDirectory() + "/scenes/ or a scene file relative to " +
         (dir.empty() ? std::string(".") : dir.string()));
}

StudyTask readTask(const YamlField& f) {
  f.expectKeys({"scene", "targets"});
  StudyTask task;
  const YamlField scene_field = f["scene"];
  task.scene = scene_field.asString();
  task.scene_path = resolveTaskScene(scene_field);
  // load it once: a protocol must not name a scene that fails at the first trial
  Scene scene;
  try {
    scene = loadSceneWithScans(task.scene_path);
  } catch (const std::exception& e) {
    scene_field.fail(std::string("a scene that loads (") + e.what() + ")");
  }
  if (!f.has("targets")) {
    if (scene.task.empty()) scene_field.fail("a scene with task targets");
    for (std::size_t i = 0; i < scene.task.size(); ++i) {
      task.targets.push_back(scene.task[i].name);
      task.target_indices.push_back(static_cast<int>(i));
    }
    return task;
  }
  const YamlField targets = f["targets"];
  if (targets.size() == 0) targets.fail("a list of at least one target of the scene");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const YamlField t = targets.at(i);
    const std::string name = t.asString();
    int index = -1;
    std::string known;
    for (std::size_t k = 0; k < scene.task.size(); ++k) {
      if (scene.task[k].name == name) index = static_cast<int>(k);
      known += (known.empty() ? "" : ", ") + scene.task[k].name;
    }
    if (index < 0) t.fail("a target of scene " + scene.name + " (" + known + ")");
    expectUnique(t, name, &seen, "target");
    task.targets.push_back(name);
    task.target_indices.push_back(index);
  }
  return task;
}

ConditionParameters readParameters(const YamlField& f, FilterMode mode, const YamlField& mode_field) {
  f.expectKeys({"activation", "activation_distance", "activation_angle", "clearance", "vsd"});
  ConditionParameters p;
  // "off" passes the command through: a limitation setting would silently do nothing
  const bool limited = mode != FilterMode::kOff;
  for (const char* key : {"activation", "activation_distance", "activation_angle", "clearance"}) {
    if (f.has(key) && !limited) {
      f[key].fail("no limitation parameter for mode " + mode_field.asString() +
                  " (it ignores the limitations)");
    }
  }
  if (f.has("activation")) {
    const std::string a = f["activation"].asString();
    if (a == "fixed") {
      p.activation = ActivationMode::kFixed;
    } else if (a == "automatic") {
      p.activation = ActivationMode::kAutomatic;
    } else {
      f["activation"].fail("fixed or automatic");
    }
  }
  // the same ranges as a scene's limitations (assets/scenes/README.md)
  if (f.has("activation_distance")) {
    p.activation_distance =
        f["activation_distance"].asDoubleIn(1e-4, 1.0, "a distance in [1e-4, 1] m");
  }
  if (f.has("activation_angle")) {
    const double angle = f["activation_angle"].asAngle();
    if (!(angle > 0 && angle <= M_PI)) f["activation_angle"].fail("an angle in (0, pi] rad");
    p.activation_angle = angle;
  }
  if (f.has("clearance")) {
    p.clearance = f["clearance"].asDoubleIn(0.0, 0.5, "a clearance in [0, 0.5] m");
  }
  if (f.has("vsd")) {
    const YamlField vsd = f["vsd"];
    if (mode != FilterMode::kVsd) {
      vsd.fail("no vsd parameters for mode " + mode_field.asString() + " (only for mode vsd)");
    }
    vsd.expectKeys({"mass", "stiffness", "damping"});
    if (vsd.has("mass")) p.vsd_mass = vsd["mass"].asDoubleIn(1e-3, 1e3, "a mass in [1e-3, 1e3] kg");
    if (vsd.has("stiffness")) {
      p.vsd_stiffness = vsd["stiffness"].asDoubleIn(0.0, 1e6, "a stiffness in [0, 1e6] N/m");
    }
    if (vsd.has("damping")) {
      p.vsd_damping = vsd["damping"].asDoubleIn(0.0, 1e5, "a damping in [0, 1e5] N s/m");
    }
  }
  return p;
}

StudyCondition readCondition(const YamlField& f, int index) {
  f.expectKeys({"name", "label", "mode", "parameters"});
  StudyCondition c;
  c.name = readName(f["name"]);
  c.label = f.has("label") ? readText(f["label"]) : defaultConditionLabel(index);
  const YamlField mode = f["mode"];
  if (!parseFilterMode(mode.asString().c_str(), &c.mode)) {
    mode.fail("a filter mode: off, stop, vsd, tr-tr, tt-rr or qp");
  }
  if (f.has("parameters")) c.parameters = readParameters(f["parameters"], c.mode, mode);
  return c;
}

OrderRule readOrder(const YamlField& f) {
  f.expectKeys({"kind", "seed"});
  OrderRule rule;
  const YamlField kind = f["kind"];
  const std::string k = kind.asString();
  if (k == "random") {
    rule.kind = OrderKind::kRandom;
    // a random order must be reproducible
    if (!f.has("seed")) {
      throw InputError(f.file(), f.line(), f.field() + ".seed", "",
                       "a seed for a random order (orders must be reproducible)");
    }
    rule.seed = readSeed(f["seed"]);
  } else if (k == "latin_square") {
    rule.kind = OrderKind::kLatinSquare;
    if (f.has("seed")) f["seed"].fail("no seed for a latin_square order (it is not random)");
  } else {
    kind.fail("random or latin_square");
  }
  return rule;
}

Practice readPractice(const YamlField& f) {
  f.expectKeys({"duration_s", "trials"});
  Practice p;
  if (f.has("duration_s")) {
    p.duration_s = f["duration_s"].asDoubleIn(0.0, 3600.0, "a duration in [0, 3600] s");
  }
  if (f.has("trials")) p.trials = readIntIn(f["trials"], 0, 100, "a number of trials in [0, 100]");
  if (!(p.duration_s > 0) && p.trials == 0) {
    f.fail("a practice duration_s above 0 or at least one practice trial");
  }
  return p;
}

StroopTask readStroop(const YamlField& f) {
  f.expectKeys({"kind", "interval_s", "colours", "penalties"});
  const YamlField kind = f["kind"];
  if (kind.asString() != "stroop") kind.fail("stroop (the only secondary task)");
  StroopTask s;
  s.interval_s = f["interval_s"].asDoubleIn(0.2, 60.0, "an interval in [0.2, 60] s");
  const YamlField colours = f["colours"];
  // the ink must differ from the word: two colours at least
  if (colours.size() < 2) colours.fail("a list of at least two colours");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < colours.size(); ++i) {
    const YamlField c = colours.at(i);
    const std::string name = c.asString();
    if (findStroopInk(name) == nullptr) {
      std::string palette;
      for (const StroopInk& ink : kStroopPalette) {
        palette += (palette.empty() ? "" : ", ") + std::string(ink.name);
      }
      c.fail("a colour of the palette (" + palette + ")");
    }
    expectUnique(c, name, &seen, "colour");
    s.colours.push_back(name);
  }
  const YamlField penalties = f["penalties"];
  penalties.expectKeys({"omission", "wrong_colour", "collision"});
  const std::string expected = "a penalty in [0, 100] mistakes";
  s.omission_penalty = readIntIn(penalties["omission"], 0, 100, expected);
  s.wrong_colour_penalty = readIntIn(penalties["wrong_colour"], 0, 100, expected);
  s.collision_penalty = readIntIn(penalties["collision"], 0, 100, expected);
  return s;
}

Questionnaire readQuestionnaire(const YamlField& f) {
  f.expectKeys({"scale_points", "anchors", "items"});
  Questionnaire q;
  q.scale_points =
      readIntIn(f["scale_points"], 2, 11, "a Likert scale of 2 to 11 points");
  const YamlField anchors = f["anchors"];
  const std::size_t n = anchors.size();
  if (n != 2 && static_cast<int>(n) != q.scale_points) {
    anchors.fail("2 anchors (the ends) or " + std::to_string(q.scale_points) +
                 " (one per point)");
  }
  for (std::size_t i = 0; i < n; ++i) q.anchors.push_back(readText(anchors.at(i)));
  const YamlField items = f["items"];
  if (items.size() == 0) items.fail("a list of at least one item");
  std::set<std::string> ids;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const YamlField item = items.at(i);
    item.expectKeys({"id", "text"});
    QuestionnaireItem qi;
    qi.id = readName(item["id"]);
    expectUnique(item["id"], qi.id, &ids, "item id");
    qi.text = readText(item["text"]);
    q.items.push_back(qi);
  }
  return q;
}

StudyPart readPart(const YamlField& f, bool has_questionnaire) {
  f.expectKeys({"name", "instructions", "task", "conditions", "order", "practice", "trials",
                "reveal_mode", "questionnaire", "secondary_task"});
  StudyPart part;
  part.name = readName(f["name"]);
  if (f.has("instructions")) part.instructions = readText(f["instructions"]);
  part.task = readTask(f["task"]);

  // conditions: unique names and labels within the part
  const YamlField conditions = f["conditions"];
  if (conditions.size() == 0) conditions.fail("a list of at least one condition");
  std::set<std::string> names;
  std::set<std::string> labels;
  for (std::size_t i = 0; i < conditions.size(); ++i) {
    const YamlField cf = conditions.at(i);
    part.conditions.push_back(readCondition(cf, static_cast<int>(i)));
    const StudyCondition& c = part.conditions.back();
    expectUnique(cf["name"], c.name, &names, "condition name");
    if (!labels.insert(c.label).second) {
      // a default label is not in the file: name the condition's line
      throw InputError(cf.file(), cf.has("label") ? cf["label"].line() : cf.line(),
                       cf.field() + ".label", c.label,
                       "a label no other condition of the part is shown");
    }
  }

  part.order = readOrder(f["order"]);
  if (f.has("practice")) part.practice = readPractice(f["practice"]);
  if (f.has("trials")) part.trials = readIntIn(f["trials"], 1, 100, "a number of trials in [1, 100]");
  if (f.has("reveal_mode")) part.reveal_mode = f["reveal_mode"].asBool();
  part.questionnaire = has_questionnaire;
  if (f.has("questionnaire")) {
    part.questionnaire = f["questionnaire"].asBool();
    if (part.questionnaire && !has_questionnaire) {
      f["questionnaire"].fail("false: the protocol has no questionnaire");
    }
  }
  if (f.has("secondary_task")) part.stroop = readStroop(f["secondary_task"]);
  return part;
}

}  // namespace

std::string defaultConditionLabel(int index) {
  // bijective base 26: A..Z, AA..AZ, BA..
  std::string label;
  for (int k = index + 1; k > 0; k = (k - 1) / 26) {
    label.insert(label.begin(), static_cast<char>('A' + (k - 1) % 26));
  }
  return label;
}

StudyProtocol loadProtocol(const std::string& path) {
  const YamlField root = YamlField::loadFile(path);
  root.expectKeys({"name", "description", "instructions", "participants", "questionnaire",
                   "parts"});
  StudyProtocol protocol;
  protocol.source = path;
  protocol.name = readName(root["name"]);
  if (root.has("description")) protocol.description = root["description"].asString();
  protocol.instructions = readText(root["instructions"]);
  if (root.has("participants")) {
    protocol.participants =
        readIntIn(root["participants"], 1, 100000, "a number of participants >= 1");
  }
  if (root.has("questionnaire")) protocol.questionnaire = readQuestionnaire(root["questionnaire"]);

  const YamlField parts = root["parts"];
  if (parts.size() == 0) parts.fail("a list of at least one part");
  std::set<std::string> names;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const YamlField pf = parts.at(i);
    protocol.parts.push_back(readPart(pf, protocol.questionnaire.has_value()));
    expectUnique(pf["name"], protocol.parts.back().name, &names, "part name");
  }
  return protocol;
}

void applyCondition(const StudyCondition& condition, TeleopConfig* config) {
  config->mode = condition.mode;
  const ConditionParameters& p = condition.parameters;
  if (p.activation) config->limitations.activation = *p.activation;
  if (p.activation_distance) config->limitations.activation_distance = *p.activation_distance;
  if (p.activation_angle) config->limitations.activation_angle = *p.activation_angle;
  if (p.clearance) config->limitations.clearance = *p.clearance;
  if (p.vsd_mass) config->filter.vsd.mass = *p.vsd_mass;
  if (p.vsd_stiffness) config->filter.vsd.stiffness = *p.vsd_stiffness;
  if (p.vsd_damping) config->filter.vsd.damping = *p.vsd_damping;
}

}  // namespace glissade::study
