// A user-study protocol: the parts of a study, their task and conditions, the order in which a
// participant meets the conditions, the practice, the questionnaire and the secondary task.
// Read once from assets/studies/*.yaml (schema: assets/studies/README.md) and validated; a
// protocol says what to run, it holds no results.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "glissade/controllers/velocity_filter.h"
#include "glissade/sim/teleop_controller.h"

namespace glissade::study {

// What a condition may change over the scene's settings; an empty optional keeps the scene's
// value (limitations) or the filter's default (VSD).
struct ConditionParameters {
  std::optional<ActivationMode> activation;   // fixed or automatic activation distances
  std::optional<double> activation_distance;  // obstacles, fixed mode [m]
  std::optional<double> activation_angle;     // joint limits and singularity bands [rad]
  std::optional<double> clearance;            // distance always kept from obstacles [m]
  std::optional<double> vsd_mass;             // VSD virtual inertia [kg]
  std::optional<double> vsd_stiffness;        // VSD spring constant [N/m]
  std::optional<double> vsd_damping;          // VSD damping [N s/m]
};

// One condition of a part: a filter mode and its parameters.
struct StudyCondition {
  std::string name;   // identifier, unique in its part; results are keyed by it
  std::string label;  // what the participant is told; by default "A", "B", ... by position
  FilterMode mode = FilterMode::kTrTr;
  ConditionParameters parameters;
};

// How the conditions of a part are ordered across participants (condition_order.h).
enum class OrderKind {
  kRandom,       // a shuffle seeded from `seed` and the participant number
  kLatinSquare,  // the rows of the balanced (Williams) Latin square, in turn
};

// The ordering rule of a part.
struct OrderRule {
  OrderKind kind = OrderKind::kLatinSquare;
  std::uint64_t seed = 0;  // kRandom only
};

// What the participant practises before each condition, with that condition's mode. Both zero
// means no practice.
struct Practice {
  double duration_s = 0.0;  // free manipulation in the task's scene [s]
  int trials = 0;           // practice runs of the task, not recorded
};

// The task of a part: a scene and the targets to reach.
struct StudyTask {
  std::string scene;                // as written in the protocol (a name or a path)
  std::string scene_path;           // the scene file it resolved to
  std::vector<std::string> targets; // names of the targets to reach, in order
  std::vector<int> target_indices;  // the same targets as indices into Scene::task
};

// One Likert item.
struct QuestionnaireItem {
  std::string id;    // identifier, unique in the questionnaire; answers are keyed by it
  std::string text;  // the statement the participant rates
};

// A Likert questionnaire asked after each condition of the parts that ask it. Answers are
// integers 1..scale_points, higher meaning more agreement with the item.
struct Questionnaire {
  int scale_points = 7;
  // Labels of the points: two (of points 1 and scale_points only) or one per point.
  std::vector<std::string> anchors;
  std::vector<QuestionnaireItem> items;
};

// The Stroop colour-naming task that divides the participant's attention: every interval_s a
// colour word is shown in a different colour's ink, and the participant names the ink.
// Mistakes are counted in penalty points.
struct StroopTask {
  double interval_s = 2.0;           // time between two words [s]
  std::vector<std::string> colours;  // the colour words and inks, at least two
  int omission_penalty = 2;          // a word left unnamed [mistakes]
  int wrong_colour_penalty = 1;      // a wrong colour named [mistakes]
  int collision_penalty = 3;         // a contact of the arm with an obstacle [mistakes]
};

// One part of a study: a task done under each of its conditions, in the participant's order.
struct StudyPart {
  std::string name;          // identifier, unique in the protocol
  std::string instructions;  // shown before the part ("" if none)
  StudyTask task;
  std::vector<StudyCondition> conditions;
  OrderRule order;
  Practice practice;          // before each condition
  int trials = 1;             // recorded runs of the task per condition
  bool reveal_mode = false;   // show the mode's name along with the label
  bool questionnaire = false; // ask the protocol's questionnaire after each condition
  std::optional<StroopTask> stroop;  // the secondary task during the recorded trials
};

// A whole study protocol.
struct StudyProtocol {
  std::string name;          // identifier
  std::string description;   // free text ("" if none)
  std::string instructions;  // shown to the participant at the start
  std::string source;        // the file it was read from
  int participants = 0;      // the planned number of participants (0: not stated)
  std::optional<Questionnaire> questionnaire;
  std::vector<StudyPart> parts;  // in the order they are run
};

// Reads and validates a protocol file (schema: assets/studies/README.md). Each part's scene is
// resolved (a path relative to the protocol file, or a name in assets/scenes/) and loaded once
// to check it and its targets. Errors are InputErrors naming the file, line, field, value and
// what was expected.
StudyProtocol loadProtocol(const std::string& path);

// The label shown by default for the condition at `index` (0-based): "A", "B", ..., "Z",
// "AA", "AB", ...
std::string defaultConditionLabel(int index);

// Sets `config`'s mode and the parameters the condition gives; the rest is left as it is
// (the scene's limitations, the filter's defaults).
void applyCondition(const StudyCondition& condition, TeleopConfig* config);

}  // namespace glissade::study
