// `glissade study PROTOCOL --participant ID` for real, under Xvfb: the app's study mode runs a
// whole session (the synthetic operator drives, an automatic experimenter keys the Stroop
// answers and fills the questionnaire), records trials that replay exactly, and a session
// killed with SIGKILL mid-trial resumes in the app with the interrupted trial repeated.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <tuple>

#include <nlohmann/json.hpp>

#include "app/run_glissade.h"
#include "app/test_files.h"

namespace glissade {
namespace {

using testing::sqlValue;

// A short protocol: one way point of ch1-waypoints under two conditions, free practice, the
// Stroop task every 0.5 s, and a two-item questionnaire.
std::string writeProtocol(const std::string& dir) {
  const std::string path = dir + "/short-study.yaml";
  std::ofstream(path) << R"(name: short-study
instructions: Welcome.
questionnaire:
  scale_points: 7
  anchors: [disagree, agree]
  items:
    - {id: comfort, text: The arm was comfortable to drive.}
    - {id: help, text: The help was welcome.}
parts:
  - name: one
    instructions: Reach the way point.
    task:
      scene: ch1-waypoints
      targets: [way_point_1]
    conditions:
      - {name: sliding, mode: tr-tr}
      - {name: stop, mode: stop}
    order: {kind: latin_square}
    practice: {duration_s: 0.5}
    trials: 1
    questionnaire: true
    secondary_task:
      kind: stroop
      interval_s: 0.5
      colours: [red, green, blue, yellow]
      penalties: {omission: 2, wrong_colour: 1, collision: 3}
)";
  return path;
}

// Runs `glissade ARGS` with an X server of its own; returns the exit code and standard output.
std::pair<int, std::string> underXvfb(const std::string& dir, const std::string& args) {
  return testing::runUnderXvfb(testing::glissadeCommand(args) + " 2>/dev/null", dir, "1920x1080x24");
}

TEST(StudyGui, ASessionRunsInTheAppAndItsTrialsReplayExactly) {
  const std::string dir = testing::testDirectory("study_gui_");
  const std::string protocol = writeProtocol(dir), db = dir + "/study.sqlite";
  const auto [code, out] = underXvfb(dir, "study " + protocol + " --participant P01 --db " + db +
                                     " --operator --kinematic --screens " + dir + "/screens");
  ASSERT_EQ(code, 0) << out;
  const nlohmann::json summary = nlohmann::json::parse(out);
  EXPECT_EQ(summary["state"], "completed");
  EXPECT_EQ(summary["trials_recorded"], 2);
  EXPECT_EQ(summary["resumed"], false);

  // the record: both conditions' trials completed in the Latin square's first order, the
  // Stroop words shown and answered, the questionnaire answered per condition
  EXPECT_EQ(sqlValue(db, "SELECT state FROM sessions"), "completed");
  EXPECT_EQ(sqlValue(db, "SELECT group_concat(condition, ' ') FROM (SELECT condition FROM trials ORDER BY ordinal)"),
            "sliding stop");
  EXPECT_EQ(sqlValue(db, "SELECT count(*) FROM trials WHERE state = 'completed'"), "2");
  EXPECT_GT(std::stoi(sqlValue(db, "SELECT count(*) FROM events WHERE kind = 'stroop_word'")), 2);
  EXPECT_GT(std::stoi(sqlValue(db, "SELECT count(*) FROM events WHERE kind = 'stroop_answer'")), 2);
  EXPECT_EQ(sqlValue(db, "SELECT count(*) FROM answers"), "4");
  EXPECT_EQ(sqlValue(db, "SELECT count(DISTINCT condition) FROM answers"), "2");
  // every tick a sample: from 0 to the trial's end at the scene's 500 Hz
  EXPECT_EQ(sqlValue(db, "SELECT (SELECT count(*) FROM samples WHERE trial_id = 1) - round(ended_sim * 500) "
                         "FROM trials WHERE id = 1"),
            "0.0");

  // the ticks recorded from the app's control thread replay headless, tick for tick
  for (int trial : {1, 2}) {
    const auto [replay_code, replay_out] =
        testing::runGlissadeOut("replay " + db + " --trial " + std::to_string(trial));
    EXPECT_EQ(replay_code, 0) << replay_out;
    EXPECT_TRUE(nlohmann::json::parse(replay_out)["identical"].get<bool>()) << replay_out;
  }

  // a screen per step for each window, at the participant window's size
  EXPECT_EQ(testing::pngSize(dir + "/screens/step04-trial-participant.png"), std::make_pair(1280, 720));
  EXPECT_EQ(testing::pngSize(dir + "/screens/step05-questionnaire-participant.png"), std::make_pair(1280, 720));
  EXPECT_NE(testing::pngSize(dir + "/screens/step04-trial-experimenter.png").first, 0);
  EXPECT_TRUE(std::filesystem::exists(dir + "/screens/step09-finished-participant.png"));

  // the participant is done: the same id again is refused, naming it and the database
  const auto [again, again_err] = testing::runGlissade("study " + protocol + " --participant P01 --db " + db +
                                                       " --operator");
  EXPECT_EQ(again, 2);
  EXPECT_NE(again_err.find("P01"), std::string::npos) << again_err;
  EXPECT_NE(again_err.find(db), std::string::npos) << again_err;
}

TEST(StudyGui, ASessionKilledMidTrialResumesInTheApp) {
  const std::string dir = testing::testDirectory("study_gui_");
  const std::string protocol = writeProtocol(dir), db = dir + "/study.sqlite";
  // the app under one X server, killed with SIGKILL once its second trial has committed samples
  const std::string count =
      "/usr/bin/python3 -c \"import sqlite3; c = sqlite3.connect('file:" + db +
      "?mode=ro', uri=True); print(c.execute('SELECT count(*) FROM samples s JOIN trials t ON "
      "t.id = s.trial_id WHERE t.ordinal = 1').fetchone()[0])\" 2>/dev/null || echo 0";
  const std::string script = testing::glissadeCommand("study " + protocol) +
                             " --participant P07 --db " + db +
                             " --operator --kinematic >/dev/null 2>&1 & pid=$!; n=0; "
                             "for i in $(seq 600); do sleep 0.1; n=$(" + count +
                             "); [ \"$n\" -gt 0 ] && break; done; kill -9 $pid; wait $pid; "
                             "echo $? $n";
  std::ofstream(dir + "/kill.sh") << script << "\n";
  const auto [code, out] = testing::runUnderXvfb("sh " + dir + "/kill.sh", dir, "1920x1080x24");
  ASSERT_EQ(code, 0) << out;
  int status = 0;
  long samples = 0;
  ASSERT_EQ(std::sscanf(out.c_str(), "%d %ld", &status, &samples), 2) << out;
  ASSERT_EQ(status, 137) << "the app ended before it was killed: " << out;
  ASSERT_GT(samples, 0);

  // intact, and as the crash left it
  EXPECT_EQ(sqlValue(db, "PRAGMA integrity_check"), "ok");
  EXPECT_EQ(sqlValue(db, "SELECT state FROM sessions"), "running");
  EXPECT_EQ(sqlValue(db, "SELECT state FROM trials WHERE ordinal = 0"), "completed");
  EXPECT_GE(std::stol(sqlValue(db, "SELECT count(*) FROM samples s JOIN trials t ON t.id = s.trial_id "
                                   "WHERE t.ordinal = 1")),
            samples);

  // the same command resumes: the first trial kept, the interrupted one repeated in its place,
  // the first condition's answers not asked again
  const auto [resumed_code, resumed_out] =
      underXvfb(dir, "study " + protocol + " --participant P07 --db " + db + " --operator --kinematic");
  ASSERT_EQ(resumed_code, 0) << resumed_out;
  const nlohmann::json summary = nlohmann::json::parse(resumed_out);
  EXPECT_EQ(summary["resumed"], true);
  EXPECT_EQ(summary["state"], "completed");
  EXPECT_EQ(summary["trials_recorded"], 1);
  EXPECT_EQ(sqlValue(db, "SELECT count(*) FROM trials WHERE state = 'repeated' AND ordinal = 1 AND "
                         "reason LIKE 'interrupted%'"),
            "1");
  EXPECT_EQ(sqlValue(db, "SELECT count(*) FROM trials WHERE state = 'completed'"), "2");
  EXPECT_EQ(sqlValue(db, "SELECT count(*) FROM answers"), "4");
  EXPECT_EQ(sqlValue(db, "PRAGMA integrity_check"), "ok");
  const std::string repeat = sqlValue(db, "SELECT id FROM trials WHERE ordinal = 1 AND state = 'completed'");
  const auto [replay_code, replay_out] = testing::runGlissadeOut("replay " + db + " --trial " + repeat);
  EXPECT_EQ(replay_code, 0) << replay_out;
}

// The experimenter's actions, played from a script through the code the window's buttons and
// keys call: a pause, a keyed Stroop answer, a repeat and an abort, each with its reason.
TEST(StudyGui, TheExperimentersActionsAreRecorded) {
  const std::string dir = testing::testDirectory("study_gui_");
  const std::string protocol = writeProtocol(dir), db = dir + "/study.sqlite";
  std::ofstream(dir + "/actions.yaml") << "actions:\n"
                                          "  - {trial: 0, t: 0.2, action: pause, for_s: 0.3}\n"
                                          "  - {trial: 0, t: 0.3, action: key, colour: red}\n"
                                          "  - {trial: 0, t: 0.6, action: repeat, reason: the participant sneezed}\n"
                                          "  - {trial: 1, t: 0.5, action: abort, reason: the participant felt unwell}\n";
  const auto [code, out] = underXvfb(dir, "study " + protocol + " --participant P02 --db " + db +
                                     " --operator --kinematic --experimenter-script " + dir + "/actions.yaml");
  ASSERT_EQ(code, 0) << out;
  EXPECT_EQ(nlohmann::json::parse(out)["state"], "completed");
  // the first trial repeated with its reason, its repetition completed in its place
  EXPECT_EQ(sqlValue(db, "SELECT reason FROM trials WHERE ordinal = 0 AND state = 'repeated'"), "the participant sneezed");
  EXPECT_EQ(sqlValue(db, "SELECT replaces_trial_id FROM trials WHERE ordinal = 0 AND state = 'completed'"),
            sqlValue(db, "SELECT id FROM trials WHERE ordinal = 0 AND state = 'repeated'"));
  // what happened in it before the repeat stays recorded: the pause, the resume, the answer
  const std::string first = sqlValue(db, "SELECT id FROM trials WHERE ordinal = 0 AND state = 'repeated'");
  EXPECT_EQ(sqlValue(db, "SELECT group_concat(kind, ' ') FROM (SELECT kind FROM events WHERE trial_id = " + first +
                         " AND kind IN ('pause', 'resume', 'stroop_answer') ORDER BY id)"),
            "pause resume stroop_answer");
  EXPECT_EQ(sqlValue(db, "SELECT json_extract(detail, '$.colour') FROM events WHERE kind = 'stroop_answer'"), "red");
  EXPECT_GT(std::stoi(sqlValue(db, "SELECT count(*) FROM samples WHERE trial_id = " + first)), 0);
  // the second aborted with its reason, before its target
  EXPECT_EQ(sqlValue(db, "SELECT state || ': ' || reason FROM trials WHERE ordinal = 1"),
            "aborted: aborted by the experimenter: the participant felt unwell");
  EXPECT_EQ(sqlValue(db, "SELECT completion_time IS NULL FROM trials WHERE ordinal = 1"), "1");
  // a key naming no colour of the task is refused before anything starts
  std::ofstream(dir + "/bad.yaml") << "actions:\n  - {trial: 1, t: 0.3, action: key, colour: purple}\n";
  const auto [bad, bad_err] = testing::runGlissade("study " + protocol + " --participant P03 --db " + db +
                                                   " --operator --experimenter-script " + dir + "/bad.yaml");
  EXPECT_EQ(bad, 2);
  EXPECT_NE(bad_err.find("bad.yaml:2"), std::string::npos) << bad_err;
  EXPECT_NE(bad_err.find("purple"), std::string::npos) << bad_err;
}

// A full disk mid-trial (rehearsed with a page limit): the error is reported, the arm holds, the
// trial stays incomplete in the record, nothing committed is lost, and the session resumes once
// there is room, repeating the trial cut short.
TEST(StudyGui, AFullDiskIsReportedAndNothingRecordedIsLost) {
  const std::string dir = testing::testDirectory("study_gui_");
  const std::string protocol = writeProtocol(dir), db = dir + "/study.sqlite";
  const auto [code, out] = underXvfb(dir, "study " + protocol + " --participant P04 --db " + db +
                                     " --operator --kinematic --db-max-pages 36");
  ASSERT_EQ(code, 1) << out;
  const nlohmann::json summary = nlohmann::json::parse(out);
  EXPECT_NE(summary["recording_error"].get<std::string>().find("SQLITE_FULL"), std::string::npos) << out;
  EXPECT_EQ(summary["state"], "open");
  EXPECT_EQ(sqlValue(db, "PRAGMA integrity_check"), "ok");
  EXPECT_EQ(sqlValue(db, "SELECT count(*) FROM trials WHERE state = 'running'"), "1");
  const std::string cut = sqlValue(db, "SELECT id FROM trials WHERE state = 'running'");
  const long committed = std::stol(sqlValue(db, "SELECT count(*) FROM samples WHERE trial_id = " + cut));
  EXPECT_GT(committed, 0);

  // with room again, the same command resumes and keeps what was committed
  const auto [again, again_out] = underXvfb(dir, "study " + protocol + " --participant P04 --db " + db +
                                            " --operator --kinematic");
  ASSERT_EQ(again, 0) << again_out;
  EXPECT_EQ(nlohmann::json::parse(again_out)["state"], "completed");
  EXPECT_EQ(sqlValue(db, "SELECT state FROM trials WHERE id = " + cut), "repeated");
  EXPECT_EQ(std::stol(sqlValue(db, "SELECT count(*) FROM samples WHERE trial_id = " + cut)), committed);
  EXPECT_EQ(sqlValue(db, "PRAGMA integrity_check"), "ok");
}

// The gamepad unplugged mid-trial and plugged back in (SDL's virtual game controller, driven by
// a script in lock-step with the loop): the tick after the unplug sends nothing, the arm holds
// while the pad is away, both events are recorded at their ticks, and the trial goes on after
// the replug.
TEST(StudyGui, AGamepadUnpluggedMidTrialHaltsTheArmAndTheTrialGoesOnAfterTheReplug) {
  const std::string dir = testing::testDirectory("study_gui_");
  const std::string protocol = dir + "/pad-study.yaml", db = dir + "/study.sqlite";
  std::ofstream(protocol) << R"(name: pad-study
instructions: Drive forward.
parts:
  - name: one
    task:
      scene: ch1-waypoints
      targets: [way_point_1]
    conditions:
      - {name: sliding, mode: tr-tr}
    order: {kind: latin_square}
    trials: 1
)";
  // the stick held forward throughout; the pad away from 0.6 s to 1.2 s
  std::ofstream(dir + "/pad.csv") << "t,lefty,leftx,connected\n"
                                     "0.0,0,0,1\n"
                                     "0.1,-0.8,0.3,1\n"
                                     "0.6,-0.8,0.3,0\n"
                                     "1.2,-0.8,0.3,1\n";
  const auto [code, out] = underXvfb(dir, "study " + protocol + " --participant P05 --db " + db +
                                     " --kinematic --timeout 2 --virtual-gamepad " + dir + "/pad.csv");
  ASSERT_EQ(code, 0) << out;
  EXPECT_EQ(nlohmann::json::parse(out)["state"], "completed");
  const std::string trial = sqlValue(db, "SELECT id FROM trials WHERE ordinal = 0");
  ASSERT_FALSE(trial.empty());
  // the trial ran on to its end after the replug (the timeout), not cut short by the unplug
  EXPECT_EQ(sqlValue(db, "SELECT state FROM trials WHERE id = " + trial), "aborted");
  EXPECT_GT(std::stod(sqlValue(db, "SELECT max(t) FROM samples WHERE trial_id = " + trial)), 1.9);
  // the pad arriving at the start, then both events, each at its row of the script (within a
  // tick or two: 2 ms at 500 Hz)
  EXPECT_EQ(sqlValue(db, "SELECT group_concat(kind, ' ') FROM (SELECT kind FROM events WHERE trial_id = " + trial +
                         " AND kind LIKE 'gamepad_%' ORDER BY id)"),
            "gamepad_attached gamepad_detached gamepad_attached");
  const double detached = std::stod(sqlValue(db, "SELECT t FROM events WHERE kind = 'gamepad_detached'"));
  const double attached =
      std::stod(sqlValue(db, "SELECT t FROM events WHERE kind = 'gamepad_attached' ORDER BY id DESC LIMIT 1"));
  EXPECT_NEAR(detached, 0.6, 0.0041);
  EXPECT_NEAR(attached, 1.2, 0.0041);
  const std::string where = " FROM samples WHERE trial_id = " + trial + " AND ";
  auto count = [&](const std::string& condition) { return std::stol(sqlValue(db, "SELECT count(*)" + where + condition)); };
  // (the 3-DOF Jaco's twist is linear only: its angular columns are NULL)
  const std::string moving = "(abs(exec_vx) + abs(exec_vy) + abs(exec_vz)) > 1e-6";
  const std::string commanded = "(abs(user_vx) + abs(user_vy) + abs(user_vz)) > 1e-6";
  // before the unplug the stick drives the arm
  const std::string before = "t > 0.3 AND t <= " + std::to_string(detached - 1e-9);
  EXPECT_GT(count(before + " AND " + moving), 5);
  // from the first tick after the unplug to the replug: no command, nothing sent, the arm still
  const std::string away = "t > " + std::to_string(detached + 1e-9) + " AND t <= " + std::to_string(attached - 1e-9);
  EXPECT_GT(count(away), 20);
  EXPECT_EQ(count(away + " AND " + commanded), 0);
  EXPECT_EQ(count(away + " AND " + moving), 0);
  const std::string first_away = sqlValue(db, "SELECT min(tick)" + where + away);
  EXPECT_EQ(sqlValue(db, "SELECT max(abs(ee_x - (SELECT ee_x" + where + "tick = " + first_away + ")) + "
                         "abs(ee_y - (SELECT ee_y" + where + "tick = " + first_away + ")))" + where + away),
            "0.0");
  // after the replug it drives again
  EXPECT_GT(count("t > " + std::to_string(attached + 0.05) + " AND " + moving), 20);
  // --virtual-gamepad and --operator both drive: refused
  const auto [both, both_err] = testing::runGlissade("study " + protocol + " --participant P06 --db " + db +
                                                     " --operator --virtual-gamepad " + dir + "/pad.csv");
  EXPECT_EQ(both, 2);
  EXPECT_NE(both_err.find("--virtual-gamepad"), std::string::npos) << both_err;
}

TEST(StudyGui, BadArgumentsExitWithCodeTwo) {
  const std::string dir = testing::testDirectory("study_gui_");
  const std::string protocol = writeProtocol(dir);
  auto [code, err] = testing::runGlissade("study " + protocol + " --participant P01 --synthetic 2");
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find("--synthetic"), std::string::npos) << err;
  std::tie(code, err) = testing::runGlissade("study " + protocol + " --synthetic 1 --operator --db " + dir + "/x.sqlite");
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find("--participant"), std::string::npos) << err;
  std::tie(code, err) = testing::runGlissade("study " + protocol + " --participant P01 --decimation 0 --db " +
                                             dir + "/x.sqlite");
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find("--decimation"), std::string::npos) << err;
  std::tie(code, err) = testing::runGlissade("study " + protocol + " --participant ' P01' --db " + dir + "/x.sqlite");
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find("P01"), std::string::npos) << err;
}

}  // namespace
}  // namespace glissade
