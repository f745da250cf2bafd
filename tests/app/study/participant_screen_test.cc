// The participant's screens never name the algorithm: over every step of the thesis's two
// studies, the headings, status lines and prompts hold the condition's label and never its
// mode or identifier, unless the part reveals the mode; the Stroop word is the one the task
// shows, in its ink.
#include "study/participant_screen.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>
#include <vector>

#include "glissade/scene/robot_file.h"

namespace glissade::study {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::string freshDb(const std::string& name) {
  const std::string path = ::testing::TempDir() + "/participant_screen_" + name + ".sqlite";
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path + suffix);
  return path;
}

// What a participant must not read: every condition's identifier and mode, in any case, and
// the names the app gives the modes.
std::vector<std::string> forbidden(const StudyProtocol& protocol) {
  std::vector<std::string> words = {"tr-tr", "tt-rr", "t-t/r-r", "vsd", "spring", "stop", "sliding", "qp"};
  for (const StudyPart& part : protocol.parts) {
    for (const StudyCondition& c : part.conditions) {
      words.push_back(lower(c.name));
      words.push_back(lower(toString(c.mode)));
    }
  }
  return words;
}

// Walks a whole session of `protocol` (trials a few ticks long, with the Stroop word up) and
// calls `check` with every screen.
template <typename Check>
void walk(const StudyProtocol& protocol, const std::string& db_path, Check check) {
  record::StudyDatabase db(db_path);
  StudySessionOptions options;
  options.participant = "P01";
  options.dynamics = Dynamics::kKinematic;
  StudySession session(db, protocol, "text", options);
  while (!session.finished()) {
    const SessionStep step = session.step();
    if (step.kind == SessionStepKind::kTrial) {
      const nlohmann::json setup_json = session.setupJson();
      const TrialSetup setup = setupFromJson(setup_json);
      TrialRecorder trial(db, setup_json, setup, session.trialPlan());
      Simulation sim(setup.scene, setup.options);
      VectorT v = VectorT::Zero(setup.scene.robot.task_dim());
      v[2] = 0.02;  // a slow command: the clock and the Stroop task start
      for (int k = 0; k < 50; ++k) trial.record(sim.step(v), 0.0);
      ParticipantContext context;
      context.trial = &trial;
      check(session, participantScreen(session, context), &trial);
      trial.finish("test");
      session.next();
    } else {
      ParticipantContext context;
      context.practice_left = step.duration;
      check(session, participantScreen(session, context), nullptr);
      if (step.kind == SessionStepKind::kQuestionnaire) {
        session.submitAnswers(std::vector<int>(protocol.questionnaire->items.size(), 1));
      } else {
        session.next();
      }
    }
  }
  check(session, participantScreen(session, {}), nullptr);
}

class ThesisStudies : public ::testing::TestWithParam<const char*> {};

TEST_P(ThesisStudies, NoScreenNamesTheModeOrTheCondition) {
  const StudyProtocol protocol =
      loadProtocol(assetDirectory() + "/studies/" + GetParam() + ".yaml");
  const std::vector<std::string> words = forbidden(protocol);
  int screens = 0, stroop_words = 0;
  walk(protocol, freshDb(GetParam()), [&](const StudySession& session, const ParticipantScreen& screen,
                                          const TrialRecorder* trial) {
    ++screens;
    // the protocol's own instructions are its authors' text; everything else is the app's
    std::string shown = screen.heading + "\n" + screen.status + "\n" + screen.prompt;
    if (session.step().kind != SessionStepKind::kInstructions) shown += "\n" + screen.text;
    for (const std::string& w : words) {
      EXPECT_EQ(lower(shown).find(w), std::string::npos)
          << "\"" << w << "\" in the screen of step " << session.stepIndex() << ":\n" << shown;
    }
    if (const StudyCondition* c = session.condition()) {
      EXPECT_NE(screen.heading.find("Condition " + c->label), std::string::npos) << screen.heading;
    }
    const SessionStep& step = session.step();
    EXPECT_EQ(screen.scene, step.kind == SessionStepKind::kTrial || step.kind == SessionStepKind::kPractice);
    // the Stroop word: on recorded trials of a part with the task, as the task shows it
    const bool stroop = trial != nullptr && !step.practice && session.part()->stroop.has_value();
    ASSERT_EQ(screen.stroop.has_value(), stroop) << "step " << session.stepIndex();
    if (stroop) {
      ++stroop_words;
      const StroopWord& w = *trial->stroop()->current();
      const auto& colours = trial->stroop()->task().colours;
      EXPECT_EQ(lower(screen.stroop->word), colours[w.word]);
      EXPECT_EQ(screen.stroop->ink.name, colours[w.ink]);
      EXPECT_NE(screen.stroop->ink.name, lower(screen.stroop->word));
    }
  });
  EXPECT_GT(screens, 6);
  if (std::string(GetParam()) == "ch1-study") {
    EXPECT_EQ(stroop_words, 2);  // the second part's
  }
}

INSTANTIATE_TEST_SUITE_P(Protocols, ThesisStudies, ::testing::Values("ch1-study", "ch3-study"),
                         [](const auto& info) { return std::string(info.param) == "ch1-study" ? "ch1" : "ch3"; });

TEST(ParticipantScreen, APartThatRevealsTheModeNamesIt) {
  StudyProtocol protocol = loadProtocol(assetDirectory() + "/studies/ch1-study.yaml");
  for (StudyPart& part : protocol.parts) part.reveal_mode = true;
  int named = 0;
  walk(protocol, freshDb("reveal"), [&](const StudySession& session, const ParticipantScreen& screen,
                                        const TrialRecorder*) {
    if (const StudyCondition* c = session.condition()) {
      std::string mode = toString(c->mode);
      std::transform(mode.begin(), mode.end(), mode.begin(), [](unsigned char ch) { return std::toupper(ch); });
      EXPECT_NE(screen.heading.find("(" + mode + ")"), std::string::npos) << screen.heading;
      ++named;
    }
  });
  EXPECT_EQ(named, 4);  // two parts of two conditions, one trial each, no practice
}

TEST(ParticipantScreen, PauseAndAnUnpluggedPadAreShownInTheStatus) {
  const StudyProtocol protocol = loadProtocol(assetDirectory() + "/studies/ch3-study.yaml");
  record::StudyDatabase db(freshDb("status"));
  StudySessionOptions options;
  options.participant = "P01";
  StudySession session(db, protocol, "text", options);
  while (session.step().kind != SessionStepKind::kPractice) session.next();
  ParticipantContext context;
  context.practice_left = 83.2;
  EXPECT_EQ(participantScreen(session, context).status, "84 s left");
  context.paused = true;
  EXPECT_EQ(participantScreen(session, context).status, "Paused");
  context.pad_connected = false;
  EXPECT_NE(participantScreen(session, context).status.find("unplugged"), std::string::npos);
}

}  // namespace
}  // namespace glissade::study
