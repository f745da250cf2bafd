// Study protocols: the shipped ones load and say what the thesis says (1.6, 3.3); every
// mistake in a protocol names the file, line, field and value.
#include "study/protocol.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/study/quick_trial_scene.h"
#include "glissade/io/input_error.h"
#include "study/condition_order.h"
#include "test_directory.h"

namespace glissade::study {
namespace {

const std::string kStudies = std::string(GLISSADE_TEST_ASSET_DIR) + "/studies/";

// A fresh directory of this test's own: ctest runs tests in parallel processes.
using glissade::testing::freshTestDirectory;

using testing::writeFile;

// A small valid protocol; the error tests change one line of it or add lines at its end.
const std::string kValid = R"(name: t
instructions: go
parts:
  - name: p
    task: {scene: ch1-waypoints}
    conditions:
      - {name: a, mode: tr-tr}
      - {name: b, mode: stop}
    order: {kind: latin_square}
)";

// kValid with line `line` (1-based) replaced by `text`.
std::string withLine(int line, const std::string& text) {
  std::istringstream in(kValid);
  std::string out;
  std::string l;
  for (int i = 1; std::getline(in, l); ++i) out += (i == line ? text : l) + "\n";
  return out;
}

// kValid followed by `text` (from line 10 on).
std::string withExtra(const std::string& text) { return kValid + text; }

// The protocol's error message ("" if it loads).
std::string errorOf(const std::string& path) {
  try {
    loadProtocol(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Writes `text` as this test's protocol and checks its error names the file, the line, the
// field and the value (then "expected ..."); returns the message.
std::string expectError(const std::string& text, int line, const std::string& field,
                        const std::string& value) {
  const std::string path = freshTestDirectory() + "/protocol.yaml";
  writeFile(path, text);
  const std::string message = errorOf(path);
  const std::string head =
      path + ":" + std::to_string(line) + ": " + field + ": " + value + ": expected ";
  EXPECT_EQ(message.substr(0, head.size()), head) << "message: " << message;
  return message;
}

TEST(ShippedProtocols, Chapter1IsTheThesisStudy) {
  const StudyProtocol p = loadProtocol(kStudies + "ch1-study.yaml");
  EXPECT_EQ(p.name, "ch1-study");
  EXPECT_EQ(p.participants, 13);  // 1.6: thirteen subjects
  EXPECT_FALSE(p.instructions.empty());
  EXPECT_FALSE(p.questionnaire.has_value());  // chapter 1 reports no questionnaire
  ASSERT_EQ(p.parts.size(), 2u);              // 1.6.2 full attention, 1.6.3 divided attention
  EXPECT_EQ(p.parts[0].name, "full-attention");
  EXPECT_EQ(p.parts[1].name, "divided-attention");
  for (const StudyPart& part : p.parts) {
    // with the sliding algorithm, and without it (velocity set to zero at a limitation)
    ASSERT_EQ(part.conditions.size(), 2u) << part.name;
    EXPECT_EQ(part.conditions[0].mode, FilterMode::kTrTr) << part.name;
    EXPECT_EQ(part.conditions[1].mode, FilterMode::kStop) << part.name;
    // subjects were not told which algorithm was used
    EXPECT_EQ(part.conditions[0].label, "A");
    EXPECT_EQ(part.conditions[1].label, "B");
    EXPECT_FALSE(part.reveal_mode) << part.name;
    EXPECT_FALSE(part.questionnaire) << part.name;
    // the order varied between subjects: AB, BA, ...
    EXPECT_EQ(part.order.kind, OrderKind::kLatinSquare) << part.name;
    EXPECT_EQ(conditionOrder(part, 0), (std::vector<int>{0, 1}));
    EXPECT_EQ(conditionOrder(part, 1), (std::vector<int>{1, 0}));
    // the way points of Fig. 1.5
    EXPECT_EQ(std::filesystem::path(part.task.scene_path).filename(), "ch1-waypoints.yaml");
    EXPECT_EQ(part.task.targets.size(), 4u);
    EXPECT_EQ(part.trials, 1);
  }
  // 13 participants cannot balance two conditions; 12 or 14 would
  EXPECT_FALSE(firstParticipantsBalanced(p.parts[0], p.participants));
  EXPECT_TRUE(firstParticipantsBalanced(p.parts[0], 12));
  // 1.6.3: a colour every two seconds; omission 2, wrong colour 1, collision 3 mistakes
  EXPECT_FALSE(p.parts[0].stroop.has_value());
  ASSERT_TRUE(p.parts[1].stroop.has_value());
  const StroopTask& s = *p.parts[1].stroop;
  EXPECT_DOUBLE_EQ(s.interval_s, 2.0);
  EXPECT_EQ(s.omission_penalty, 2);
  EXPECT_EQ(s.wrong_colour_penalty, 1);
  EXPECT_EQ(s.collision_penalty, 3);
  // the thesis's example: the word blue in a red font
  EXPECT_NE(std::find(s.colours.begin(), s.colours.end(), "red"), s.colours.end());
  EXPECT_NE(std::find(s.colours.begin(), s.colours.end(), "blue"), s.colours.end());
}

TEST(ShippedProtocols, Chapter3IsTheThesisStudy) {
  const StudyProtocol p = loadProtocol(kStudies + "ch3-study.yaml");
  EXPECT_EQ(p.name, "ch3-study");
  EXPECT_EQ(p.participants, 13);  // 3.3: thirteen test subjects
  ASSERT_EQ(p.parts.size(), 2u);

  // 3.3.1 full-task tests: TR-TR, T-T/R-R and V.S.D. in random order, practice first
  const StudyPart& full = p.parts[0];
  EXPECT_EQ(full.name, "full-task");
  ASSERT_EQ(full.conditions.size(), 3u);
  EXPECT_EQ(full.conditions[0].mode, FilterMode::kTrTr);
  EXPECT_EQ(full.conditions[1].mode, FilterMode::kTtRr);
  EXPECT_EQ(full.conditions[2].mode, FilterMode::kVsd);
  EXPECT_EQ(full.order.kind, OrderKind::kRandom);
  EXPECT_TRUE(full.practice.duration_s > 0 || full.practice.trials > 0);
  EXPECT_TRUE(full.questionnaire);
  EXPECT_FALSE(full.stroop.has_value());
  EXPECT_EQ(std::filesystem::path(full.task.scene_path).filename(), "ch3-zones.yaml");
  EXPECT_EQ(full.task.targets, (std::vector<std::string>{"zone_1", "zone_2", "zone_3"}));

  // 3.3.1 partial-task tests: the first zone only, TR-TR and stop when colliding
  const StudyPart& partial = p.parts[1];
  EXPECT_EQ(partial.name, "partial-task");
  ASSERT_EQ(partial.conditions.size(), 2u);
  EXPECT_EQ(partial.conditions[0].mode, FilterMode::kTrTr);
  EXPECT_EQ(partial.conditions[1].mode, FilterMode::kStop);
  EXPECT_EQ(partial.task.scene_path, full.task.scene_path);
  EXPECT_EQ(partial.task.targets, (std::vector<std::string>{"zone_1"}));
  EXPECT_EQ(partial.task.target_indices, (std::vector<int>{0}));
  EXPECT_FALSE(partial.questionnaire);  // 3.3.4 reports the QUEAD for the full task only

  // 3.3.4: five QUEAD questions (1, 3, 9, 11, 13) on a seven-point Likert scale
  ASSERT_TRUE(p.questionnaire.has_value());
  const Questionnaire& q = *p.questionnaire;
  EXPECT_EQ(q.scale_points, 7);
  EXPECT_EQ(q.anchors.size(), 2u);
  ASSERT_EQ(q.items.size(), 5u);
  const std::vector<std::string> ids = {"quead_01", "quead_03", "quead_09", "quead_11",
                                        "quead_13"};
  for (std::size_t i = 0; i < ids.size(); ++i) {
    EXPECT_EQ(q.items[i].id, ids[i]);
    EXPECT_FALSE(q.items[i].text.empty());
  }

  // the algorithms are not named to the participants
  for (const StudyPart& part : p.parts) {
    EXPECT_FALSE(part.reveal_mode) << part.name;
    for (std::size_t i = 0; i < part.conditions.size(); ++i) {
      EXPECT_EQ(part.conditions[i].label, defaultConditionLabel(static_cast<int>(i)));
    }
    // each participant meets every condition once
    for (int i = 0; i < p.participants; ++i) {
      std::vector<int> order = conditionOrder(part, i);
      std::sort(order.begin(), order.end());
      EXPECT_EQ(order.size(), part.conditions.size());
      for (std::size_t k = 0; k < order.size(); ++k) EXPECT_EQ(order[k], static_cast<int>(k));
    }
  }
}

TEST(Protocol, DefaultLabelsAreLettersThenPairs) {
  EXPECT_EQ(defaultConditionLabel(0), "A");
  EXPECT_EQ(defaultConditionLabel(2), "C");
  EXPECT_EQ(defaultConditionLabel(25), "Z");
  EXPECT_EQ(defaultConditionLabel(26), "AA");
  EXPECT_EQ(defaultConditionLabel(27), "AB");
  EXPECT_EQ(defaultConditionLabel(701), "ZZ");
  EXPECT_EQ(defaultConditionLabel(702), "AAA");
}

TEST(Protocol, ReadsEveryFieldAndASceneBesideIt) {
  const std::string dir = freshTestDirectory();
  // a small scene of its own, found relative to the protocol file and not to the working
  // directory
  writeFile(dir + "/scenes/mini.yaml", R"(name: mini
robot: jaco3
start: [3.141592653589793, 4.0, 1.1]
task:
  - {name: here, position: [0.45, 0.25, 0.25], tolerance: 0.03}
  - {name: there, position: [0.5, -0.05, 0.18], tolerance: 0.03}
)");
  writeFile(dir + "/protocols/p.yaml", R"(name: every-field
description: all of it
participants: 4
instructions: go
questionnaire:
  scale_points: 3
  anchors: [no, maybe, yes]
  items:
    - {id: q1, text: "Was it fine?"}
parts:
  - name: p
    instructions: this part
    task: {scene: ../scenes/mini.yaml, targets: [there, here]}
    conditions:
      - name: v
        label: Blue
        mode: vsd
        parameters:
          activation: automatic
          activation_distance: 0.04
          activation_angle: 10 deg
          clearance: 0.01
          vsd: {mass: 1.5, stiffness: 800, damping: 20}
      - {name: o, mode: off}
    order: {kind: random, seed: 18446744073709551615}
    practice: {duration_s: 30, trials: 2}
    trials: 3
    reveal_mode: true
    secondary_task:
      kind: stroop
      interval_s: 1.5
      colours: [green, yellow]
      penalties: {omission: 4, wrong_colour: 0, collision: 5}
  - name: q
    task: {scene: ch3-zones}
    conditions: [{name: s, mode: stop}]
    order: {kind: latin_square}
    questionnaire: false
)");
  const StudyProtocol p = loadProtocol(dir + "/protocols/p.yaml");
  EXPECT_EQ(p.source, dir + "/protocols/p.yaml");
  EXPECT_EQ(p.description, "all of it");
  EXPECT_EQ(p.participants, 4);
  ASSERT_TRUE(p.questionnaire.has_value());
  EXPECT_EQ(p.questionnaire->scale_points, 3);
  EXPECT_EQ(p.questionnaire->anchors, (std::vector<std::string>{"no", "maybe", "yes"}));
  ASSERT_EQ(p.parts.size(), 2u);

  const StudyPart& a = p.parts[0];
  EXPECT_EQ(a.instructions, "this part");
  EXPECT_TRUE(std::filesystem::equivalent(a.task.scene_path, dir + "/scenes/mini.yaml"));
  EXPECT_EQ(a.task.targets, (std::vector<std::string>{"there", "here"}));
  EXPECT_EQ(a.task.target_indices, (std::vector<int>{1, 0}));
  ASSERT_EQ(a.conditions.size(), 2u);
  EXPECT_EQ(a.conditions[0].label, "Blue");
  EXPECT_EQ(a.conditions[1].label, "B");  // the default follows the position
  EXPECT_EQ(a.conditions[1].mode, FilterMode::kOff);
  EXPECT_EQ(a.order.kind, OrderKind::kRandom);
  EXPECT_EQ(a.order.seed, 18446744073709551615u);
  EXPECT_DOUBLE_EQ(a.practice.duration_s, 30.0);
  EXPECT_EQ(a.practice.trials, 2);
  EXPECT_EQ(a.trials, 3);
  EXPECT_TRUE(a.reveal_mode);
  EXPECT_TRUE(a.questionnaire);  // the default when the protocol has one
  ASSERT_TRUE(a.stroop.has_value());
  EXPECT_DOUBLE_EQ(a.stroop->interval_s, 1.5);
  EXPECT_EQ(a.stroop->colours, (std::vector<std::string>{"green", "yellow"}));
  EXPECT_EQ(a.stroop->omission_penalty, 4);
  EXPECT_EQ(a.stroop->wrong_colour_penalty, 0);
  EXPECT_EQ(a.stroop->collision_penalty, 5);
  EXPECT_FALSE(p.parts[1].questionnaire);

  // the condition's parameters land in the controller's configuration; the rest stays
  TeleopConfig config;
  config.limitations.activation_distance = 0.03;
  const double default_angle = config.limitations.activation_angle;
  applyCondition(a.conditions[0], &config);
  EXPECT_EQ(config.mode, FilterMode::kVsd);
  EXPECT_EQ(config.limitations.activation, ActivationMode::kAutomatic);
  EXPECT_DOUBLE_EQ(config.limitations.activation_distance, 0.04);
  EXPECT_NEAR(config.limitations.activation_angle, 10.0 * M_PI / 180.0, 1e-12);
  EXPECT_DOUBLE_EQ(config.limitations.clearance, 0.01);
  EXPECT_DOUBLE_EQ(config.filter.vsd.mass, 1.5);
  EXPECT_DOUBLE_EQ(config.filter.vsd.stiffness, 800.0);
  EXPECT_DOUBLE_EQ(config.filter.vsd.damping, 20.0);
  TeleopConfig untouched;
  untouched.limitations.activation_distance = 0.03;
  applyCondition(p.parts[1].conditions[0], &untouched);
  EXPECT_EQ(untouched.mode, FilterMode::kStop);
  EXPECT_DOUBLE_EQ(untouched.limitations.activation_distance, 0.03);
  EXPECT_DOUBLE_EQ(untouched.limitations.activation_angle, default_angle);
  EXPECT_DOUBLE_EQ(untouched.filter.vsd.stiffness, VsdParameters{}.stiffness);
}

TEST(ProtocolErrors, TheValidBaseLoads) {
  const std::string path = freshTestDirectory() + "/protocol.yaml";
  writeFile(path, kValid);
  EXPECT_EQ(errorOf(path), "");
}

TEST(ProtocolErrors, MissingFileNamesIt) {
  const std::string path = freshTestDirectory() + "/nowhere.yaml";
  EXPECT_EQ(errorOf(path), path + ": file: " + path + ": expected a readable YAML file");
}

TEST(ProtocolErrors, UnknownKeys) {
  expectError(withExtra("colour: red\n"), 10, "colour", "colour");
  expectError(withLine(7, "      - {name: a, mode: tr-tr, colour: red}"), 7,
              "parts[0].conditions[0].colour", "colour");
  expectError(withLine(5, "    task: {scene: ch1-waypoints, zones: 3}"), 5, "parts[0].task.zones",
              "zones");
  expectError(withLine(7, "      - {name: a, mode: tr-tr, parameters: {stiffness: 3}}"), 7,
              "parts[0].conditions[0].parameters.stiffness", "stiffness");
}

TEST(ProtocolErrors, MissingFields) {
  expectError(withLine(1, "description: no name"), 1, "name", "(missing)");
  expectError(withLine(2, "description: no instructions"), 1, "instructions", "(missing)");
  expectError(withLine(9, "    trials: 1"), 4, "parts[0].order", "(missing)");
  expectError(withLine(7, "      - {name: a}"), 7, "parts[0].conditions[0].mode", "(missing)");
}

TEST(ProtocolErrors, BadNamesAndTexts) {
  expectError(withLine(1, "name: two words"), 1, "name", "two words");
  expectError(withLine(2, "instructions: ' '"), 2, "instructions", " ");
  expectError(withLine(7, "      - {name: a, label: '', mode: tr-tr}"), 7,
              "parts[0].conditions[0].label", "(missing)");
}

TEST(ProtocolErrors, UnknownMode) {
  const std::string m = expectError(withLine(7, "      - {name: a, mode: sliding}"), 7,
                                    "parts[0].conditions[0].mode", "sliding");
  EXPECT_NE(m.find("tr-tr"), std::string::npos) << m;
}

TEST(ProtocolErrors, SceneThatDoesNotExist) {
  expectError(withLine(5, "    task: {scene: ch9-nowhere}"), 5, "parts[0].task.scene",
              "ch9-nowhere");
  // a path that is not beside the protocol is not looked up in the working directory
  expectError(withLine(5, "    task: {scene: nowhere/ch1-waypoints.yaml}"), 5,
              "parts[0].task.scene", "nowhere/ch1-waypoints.yaml");
}

TEST(ProtocolErrors, SceneThatDoesNotLoad) {
  const std::string dir = freshTestDirectory();
  writeFile(dir + "/broken.yaml", "name: broken\nrobot: no-such-robot\nstart: [0, 0, 0]\n");
  const std::string path = dir + "/protocol.yaml";
  writeFile(path, withLine(5, "    task: {scene: broken.yaml}"));
  const std::string m = errorOf(path);
  const std::string head = path + ":5: parts[0].task.scene: broken.yaml: expected a scene that loads (";
  EXPECT_EQ(m.substr(0, head.size()), head) << m;
  // and the scene's own error, with its file and line
  EXPECT_NE(m.find(dir + "/broken.yaml:2", head.size()), std::string::npos) << m;
}

TEST(ProtocolErrors, SceneWithoutTargets) {
  const std::string dir = freshTestDirectory();
  writeFile(dir + "/empty.yaml", "name: empty\nrobot: jaco3\nstart: [3.141592653589793, 4.0, 1.1]\n");
  const std::string path = dir + "/protocol.yaml";
  writeFile(path, withLine(5, "    task: {scene: empty.yaml}"));
  const std::string m = errorOf(path);
  EXPECT_EQ(m, path + ":5: parts[0].task.scene: empty.yaml: expected a scene with task targets");
}

TEST(ProtocolErrors, TargetsTheSceneLacksOrRepeats) {
  const std::string m = expectError(
      withLine(5, "    task: {scene: ch1-waypoints, targets: [way_point_9]}"), 5,
      "parts[0].task.targets[0]", "way_point_9");
  EXPECT_NE(m.find("way_point_1"), std::string::npos) << m;
  expectError(withLine(5, "    task: {scene: ch1-waypoints, targets: [way_point_1, way_point_1]}"),
              5, "parts[0].task.targets[1]", "way_point_1");
  expectError(withLine(5, "    task: {scene: ch1-waypoints, targets: []}"), 5,
              "parts[0].task.targets", "(a sequence)");
}

TEST(ProtocolErrors, DuplicateNames) {
  expectError(withLine(8, "      - {name: a, mode: stop}"), 8, "parts[0].conditions[1].name", "a");
  // a label that clashes with a default one names the condition that gets it
  expectError(withLine(7, "      - {name: a, label: B, mode: tr-tr}"), 8,
              "parts[0].conditions[1].label", "B");
  expectError(withExtra(R"(  - name: p
    task: {scene: ch1-waypoints}
    conditions: [{name: a, mode: stop}]
    order: {kind: latin_square}
)"),
              10, "parts[1].name", "p");
}

TEST(ProtocolErrors, EmptyLists) {
  expectError(R"(name: t
instructions: go
parts:
  - name: p
    task: {scene: ch1-waypoints}
    conditions: []
    order: {kind: latin_square}
)",
              6, "parts[0].conditions", "(a sequence)");
  expectError("name: t\ninstructions: go\nparts: []\n", 3, "parts", "(a sequence)");
}

TEST(ProtocolErrors, ConditionOrder) {
  expectError(withLine(9, "    order: {kind: shuffled}"), 9, "parts[0].order.kind", "shuffled");
  expectError(withLine(9, "    order: {kind: random}"), 9, "parts[0].order.seed", "(missing)");
  expectError(withLine(9, "    order: {kind: random, seed: -1}"), 9, "parts[0].order.seed", "-1");
  expectError(withLine(9, "    order: {kind: random, seed: 18446744073709551616}"), 9,
              "parts[0].order.seed", "18446744073709551616");
  expectError(withLine(9, "    order: {kind: latin_square, seed: 3}"), 9, "parts[0].order.seed",
              "3");
}

TEST(ProtocolErrors, ParametersThatDoNotExistOrApply) {
  expectError(withLine(7, "      - {name: a, mode: tr-tr, parameters: {vsd: {stiffness: 100}}}"), 7,
              "parts[0].conditions[0].parameters.vsd", "(a mapping)");
  expectError(withLine(7, "      - {name: a, mode: vsd, parameters: {vsd: {spring: 100}}}"), 7,
              "parts[0].conditions[0].parameters.vsd.spring", "spring");
  expectError(withLine(7, "      - {name: a, mode: vsd, parameters: {vsd: {mass: 0}}}"), 7,
              "parts[0].conditions[0].parameters.vsd.mass", "0");
  expectError(withLine(7, "      - {name: a, mode: tr-tr, parameters: {activation_distance: 2}}"), 7,
              "parts[0].conditions[0].parameters.activation_distance", "2");
  expectError(withLine(7, "      - {name: a, mode: tr-tr, parameters: {activation: sometimes}}"), 7,
              "parts[0].conditions[0].parameters.activation", "sometimes");
  expectError(withLine(7, "      - {name: a, mode: tr-tr, parameters: {activation_angle: -0.1}}"), 7,
              "parts[0].conditions[0].parameters.activation_angle", "-0.1");
  expectError(withLine(7, "      - {name: a, mode: off, parameters: {clearance: 0.01}}"), 7,
              "parts[0].conditions[0].parameters.clearance", "0.01");
}

TEST(ProtocolErrors, PracticeTrialsAndFlags) {
  expectError(withExtra("    practice: {duration_s: 0}\n"), 10, "parts[0].practice", "(a mapping)");
  expectError(withExtra("    practice: {duration_s: -5}\n"), 10, "parts[0].practice.duration_s",
              "-5");
  expectError(withExtra("    practice: {trials: 1.5}\n"), 10, "parts[0].practice.trials", "1.5");
  expectError(withExtra("    trials: 0\n"), 10, "parts[0].trials", "0");
  expectError(withExtra("    reveal_mode: yes\n"), 10, "parts[0].reveal_mode", "yes");
  // a part cannot ask for a questionnaire the protocol lacks
  expectError(withExtra("    questionnaire: true\n"), 10, "parts[0].questionnaire", "true");
  expectError(withLine(2, "instructions: go\nparticipants: 0"), 3, "participants", "0");
}

TEST(ProtocolErrors, Questionnaire) {
  const auto questionnaire = [](const std::string& points, const std::string& anchors,
                                const std::string& items) {
    return withExtra("questionnaire:\n  scale_points: " + points + "\n  anchors: " + anchors +
                     "\n  items:\n" + items);
  };
  const std::string item = "    - {id: q1, text: \"Fine?\"}\n";
  // lines: 10 questionnaire, 11 scale_points, 12 anchors, 13 items, 14 the first item
  expectError(questionnaire("1", "[no, yes]", item), 11, "questionnaire.scale_points", "1");
  expectError(questionnaire("seven", "[no, yes]", item), 11, "questionnaire.scale_points", "seven");
  expectError(questionnaire("7", "[no, maybe, yes]", item), 12, "questionnaire.anchors",
              "(a sequence)");
  expectError(questionnaire("7", "[no, '']", item), 12, "questionnaire.anchors[1]", "(missing)");
  expectError(questionnaire("7", "[no, yes]", item + item), 15, "questionnaire.items[1].id", "q1");
  expectError(questionnaire("7", "[no, yes]", "    - {id: q1}\n"), 14,
              "questionnaire.items[0].text", "(missing)");
  expectError(questionnaire("7", "[no, yes]", "    - {id: q1, text: a, scale: 5}\n"), 14,
              "questionnaire.items[0].scale", "scale");
}

TEST(ProtocolErrors, SecondaryTask) {
  const auto stroop = [](const std::string& kind, const std::string& interval,
                         const std::string& colours, const std::string& penalties) {
    return withExtra("    secondary_task:\n      kind: " + kind + "\n      interval_s: " +
                     interval + "\n      colours: " + colours + "\n      penalties: " +
                     penalties + "\n");
  };
  const std::string colours = "[red, blue]";
  const std::string penalties = "{omission: 2, wrong_colour: 1, collision: 3}";
  // lines: 10 secondary_task, 11 kind, 12 interval_s, 13 colours, 14 penalties
  expectError(stroop("n-back", "2", colours, penalties), 11, "parts[0].secondary_task.kind",
              "n-back");
  expectError(stroop("stroop", "0", colours, penalties), 12, "parts[0].secondary_task.interval_s",
              "0");
  expectError(stroop("stroop", "2", "[red]", penalties), 13, "parts[0].secondary_task.colours",
              "(a sequence)");
  expectError(stroop("stroop", "2", "[red, bleu]", penalties), 13,
              "parts[0].secondary_task.colours[1]", "bleu");
  expectError(stroop("stroop", "2", "[red, red]", penalties), 13,
              "parts[0].secondary_task.colours[1]", "red");
  expectError(stroop("stroop", "2", colours, "{omission: -1, wrong_colour: 1, collision: 3}"), 14,
              "parts[0].secondary_task.penalties.omission", "-1");
  expectError(stroop("stroop", "2", colours, "{omission: 2, wrong_colour: 1}"), 14,
              "parts[0].secondary_task.penalties.collision", "(missing)");
  expectError(stroop("stroop", "2", colours, "{omission: 2, wrong: 1, collision: 3}"), 14,
              "parts[0].secondary_task.penalties.wrong", "wrong");
}

}  // namespace
}  // namespace glissade::study
