// `glissade study --synthetic`, `export` and `replay` end to end: a synthetic ch3 study into a
// database, its tidy CSV, a trial replayed exactly (and a tampered one not), and bad arguments.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/run_glissade.h"
#include "app/test_files.h"

namespace glissade {
namespace {

// The rows of a CSV file without quoted commas or newlines in the columns read (Python's csv
// module reads the file, so that the quoting is checked too).
std::vector<std::map<std::string, std::string>> readCsv(const std::string& path,
                                                        const std::vector<std::string>& columns) {
  std::string script = "import csv,sys\nfor r in csv.DictReader(open(sys.argv[1], newline='')):\n  print('|'.join(r[c] for c in sys.argv[2:]))\n";
  const std::string py = testing::testDirectory("csv_") + "/read.py";
  std::ofstream(py) << script;
  std::string cmd = "/usr/bin/python3 " + py + " '" + path + "'";
  for (const std::string& c : columns) cmd += " " + c;
  const auto [code, out] = testing::runShell(cmd);
  EXPECT_EQ(code, 0) << out;
  std::vector<std::map<std::string, std::string>> rows;
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);) {
    std::map<std::string, std::string> row;
    std::istringstream fields(line);
    std::string field;
    for (const std::string& c : columns) {
      std::getline(fields, field, '|');
      row[c] = field;
    }
    rows.push_back(row);
  }
  return rows;
}

TEST(StudyCommand, ASyntheticStudyIsRecordedExportedAndReplayedExactly) {
  const std::string dir = testing::testDirectory("study_");
  const std::string db = dir + "/ch3.sqlite";
  const auto [code, out] = testing::runGlissadeOut("study ch3-study --synthetic 2 --seed 5 --timeout 60 --db " + db);
  ASSERT_EQ(code, 0) << out;
  const nlohmann::json summary = nlohmann::json::parse(out);
  EXPECT_EQ(summary["participants"], 2);
  EXPECT_EQ(summary["trials"], 10);  // ch3: 3 conditions of the full task, 2 of the partial one

  // the tidy CSV: one row per trial, the questionnaire after each full-task condition
  ASSERT_EQ(testing::runGlissade("export " + db + " --csv " + dir + "/csv").first, 0);
  const auto trials = readCsv(dir + "/csv/trials.csv", {"trial", "participant", "part", "condition", "mode",
                                                        "state", "completion_time", "practice"});
  ASSERT_EQ(trials.size(), 10u);
  std::map<std::string, int> per_condition;
  for (const auto& t : trials) {
    ++per_condition[t.at("part") + "/" + t.at("condition")];
    EXPECT_EQ(t.at("practice"), "0");
    if (t.at("state") == "completed") {
      EXPECT_GT(std::stod(t.at("completion_time")), 1.0) << t.at("trial");
    } else {
      EXPECT_EQ(t.at("state"), "aborted");
      EXPECT_EQ(t.at("completion_time"), "");
    }
  }
  EXPECT_EQ(per_condition["0/tr-tr"], 2);
  EXPECT_EQ(per_condition["0/tt-rr"], 2);
  EXPECT_EQ(per_condition["0/vsd"], 2);
  EXPECT_EQ(per_condition["1/tr-tr"], 2);
  EXPECT_EQ(per_condition["1/stop"], 2);
  const auto answers = readCsv(dir + "/csv/answers.csv", {"participant", "part", "condition", "item", "value"});
  EXPECT_EQ(answers.size(), 2u * 3u * 5u);  // 2 participants, 3 conditions, 5 QUEAD items
  for (const auto& a : answers) {
    EXPECT_GE(std::stoi(a.at("value")), 1);
    EXPECT_LE(std::stoi(a.at("value")), 7);
  }

  // the analysis reads the same database
  const auto [analyze_code, analyze_out] = testing::runGlissadeOut("analyze " + db + " --out " + dir + "/report");
  ASSERT_EQ(analyze_code, 0) << analyze_out;
  EXPECT_TRUE(std::filesystem::exists(dir + "/report/report.md"));
  std::ifstream stats_file(dir + "/report/stats.json");
  const nlohmann::json stats = nlohmann::json::parse(stats_file);
  ASSERT_EQ(stats["parts"].size(), 2u);
  EXPECT_EQ(stats["parts"][0]["conditions"].size(), 3u);

  // a recorded trial replays tick for tick
  const std::string first = trials.front().at("trial");
  const auto [replay_code, replay_out] = testing::runGlissadeOut("replay " + db + " --trial " + first + " --out " + dir + "/replay");
  ASSERT_EQ(replay_code, 0) << replay_out;
  const nlohmann::json replay = nlohmann::json::parse(replay_out);
  EXPECT_TRUE(replay["identical"].get<bool>());
  EXPECT_GT(replay["ticks"].get<int>(), 100);
  EXPECT_EQ(replay["max_q_difference_rad"].get<double>(), 0.0);
  EXPECT_TRUE(std::filesystem::exists(dir + "/replay/trace.csv"));
  // ...and a record changed by a hair does not
  const std::string tamper = "/usr/bin/python3 -c \"import sqlite3; c = sqlite3.connect('" + db +
                             "'); c.execute('UPDATE samples SET user_vx = user_vx + 1e-3 WHERE trial_id = " +
                             first + " AND tick = 50'); c.commit()\"";
  ASSERT_EQ(testing::runShell(tamper).first, 0);
  const auto [tampered_code, tampered_out] = testing::runGlissadeOut("replay " + db + " --trial " + first);
  EXPECT_EQ(tampered_code, 1) << tampered_out;
  EXPECT_FALSE(nlohmann::json::parse(tampered_out)["identical"].get<bool>());

  // the same seed gives the same study
  const std::string again = dir + "/again.sqlite";
  ASSERT_EQ(testing::runGlissade("study ch3-study --synthetic 2 --seed 5 --timeout 60 --db " + again).first, 0);
  ASSERT_EQ(testing::runGlissade("export " + again + " --csv " + dir + "/again").first, 0);
  const auto repeated = readCsv(dir + "/again/trials.csv", {"trial", "participant", "part", "condition", "mode",
                                                            "state", "completion_time", "practice"});
  ASSERT_EQ(repeated.size(), trials.size());
  for (std::size_t i = 0; i < trials.size(); ++i) {
    EXPECT_EQ(repeated[i].at("completion_time"), trials[i].at("completion_time")) << i;
    EXPECT_EQ(repeated[i].at("condition"), trials[i].at("condition")) << i;
  }
}

using testing::sqlValue;

TEST(StudyCommand, AStudyKilledMidTrialResumesAndRepeatsTheTrial) {
  const std::string dir = testing::testDirectory("study_");
  const std::string db = dir + "/killed.sqlite";
  // a real child process, killed with SIGKILL once its second trial has committed samples
  std::vector<std::string> args = {GLISSADE_BINARY, "study", "ch3-study", "--synthetic", "1",
                                   "--timeout", "60", "--db", db};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t child = 0;
  ASSERT_EQ(posix_spawn(&child, argv[0], nullptr, nullptr, argv.data(), environ), 0);
  std::string samples = "0";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (!std::filesystem::exists(db)) continue;
    samples = sqlValue(db, "SELECT count(*) FROM samples s JOIN trials t ON t.id = s.trial_id WHERE t.ordinal = 1");
    if (samples.rfind("error", 0) != 0 && samples != "0") break;
  }
  ASSERT_EQ(kill(child, SIGKILL), 0);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the study ended before it was killed";
  ASSERT_NE(samples, "0") << "no sample of the second trial was committed in 60 s";

  // the database is intact, the session is as the crash left it, the samples committed are there
  EXPECT_EQ(sqlValue(db, "PRAGMA integrity_check"), "ok");
  EXPECT_EQ(sqlValue(db, "SELECT state FROM sessions"), "running");
  EXPECT_GE(std::stol(sqlValue(db, "SELECT count(*) FROM samples s JOIN trials t ON t.id = s.trial_id WHERE t.ordinal = 1")),
            std::stol(samples));
  EXPECT_EQ(sqlValue(db, "SELECT state FROM trials WHERE ordinal = 0"), "completed");

  // the same command again resumes: the first trial kept, the second repeated, the rest run
  const auto [code, out] = testing::runGlissadeOut("study ch3-study --synthetic 1 --timeout 60 --db " + db);
  ASSERT_EQ(code, 0) << out;
  const nlohmann::json summary = nlohmann::json::parse(out);
  EXPECT_EQ(summary["resumed_sessions"], 1);
  EXPECT_EQ(summary["kept_trials"], 1);
  EXPECT_EQ(summary["trials"], 4);
  EXPECT_EQ(sqlValue(db, "SELECT state FROM sessions"), "completed");
  EXPECT_EQ(sqlValue(db, "SELECT count(*) FROM trials WHERE state = 'repeated' AND ordinal = 1 AND reason LIKE 'interrupted%'"), "1");
  EXPECT_EQ(sqlValue(db, "SELECT count(*) FROM trials WHERE state != 'repeated'"), "5");
  EXPECT_EQ(sqlValue(db, "SELECT count(DISTINCT ordinal) FROM trials"), "5");
  EXPECT_EQ(sqlValue(db, "PRAGMA integrity_check"), "ok");
}

// Spawns `glissade ARGS...` with its standard output and error into `log`; returns its pid.
pid_t spawnGlissade(std::vector<std::string> args, const std::string& log) {
  args.insert(args.begin(), GLISSADE_BINARY);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&files, 1, 2);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, argv[0], &files, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  return spawned == 0 ? pid : -1;
}

// Waits until `query` on `db` gives something other than "0" (or an error); false after 60 s.
bool waitForRows(const std::string& db, const std::string& query) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (!std::filesystem::exists(db)) continue;
    const std::string n = sqlValue(db, query);
    if (n.rfind("error", 0) != 0 && n != "0") return true;
  }
  return false;
}

TEST(StudyCommand, ASecondWriterIsRefusedAtOnceNamingTheFirst) {
  const std::string dir = testing::testDirectory("study_");
  const std::string db = dir + "/shared.sqlite";
  const pid_t first = spawnGlissade({"study", "ch1-study", "--synthetic", "3", "--timeout", "30",
                                     "--db", db}, dir + "/first.log");
  ASSERT_GT(first, 0);
  ASSERT_TRUE(waitForRows(db, "SELECT count(*) FROM samples")) << "the first study recorded nothing";

  // the experimenter's second click, while the first runs
  const auto started = std::chrono::steady_clock::now();
  const auto [code, err] = testing::runGlissade("study ch1-study --synthetic 3 --timeout 30 --db " + db);
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find(db + ": in use by another glissade (process " + std::to_string(first) + " on "),
            std::string::npos) << err;
  EXPECT_NE(err.find(", since 20"), std::string::npos) << err;
  EXPECT_LT(took, 5.0) << "refused at once, not after a wait";

  // the first is untouched: it finishes its three participants
  int status = 0;
  ASSERT_EQ(waitpid(first, &status, 0), first);
  std::ifstream log(dir + "/first.log");
  const std::string first_out((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << first_out;
  EXPECT_EQ(sqlValue(db, "SELECT count(*) FROM sessions WHERE state = 'completed'"), "3");
  EXPECT_EQ(sqlValue(db, "SELECT count(*) FROM sessions WHERE state != 'completed'"), "0");
  EXPECT_EQ(sqlValue(db, "SELECT count(*) FROM trials WHERE state = 'interrupted'"), "0");
}

TEST(StudyCommand, ABatchKilledInItsSecondParticipantResumesAsAWhole) {
  const std::string dir = testing::testDirectory("study_");
  const std::string db = dir + "/k.sqlite";
  const std::vector<std::string> args = {"study", "ch3-study", "--synthetic", "2", "--seed", "9",
                                         "--timeout", "60", "--db", db};
  const pid_t child = spawnGlissade(args, dir + "/killed.log");
  ASSERT_GT(child, 0);
  // killed once the second participant has samples
  const bool second = waitForRows(db, "SELECT count(*) FROM samples s JOIN trials t ON t.id = s.trial_id "
                                      "JOIN sessions n ON n.id = t.session_id WHERE n.participant_id = 'S02'");
  ASSERT_EQ(kill(child, SIGKILL), 0);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(second) << "S02 recorded nothing in 60 s";
  ASSERT_TRUE(WIFSIGNALED(status)) << "the batch ended before it was killed";
  EXPECT_EQ(sqlValue(db, "SELECT state FROM sessions WHERE participant_id = 'S01'"), "completed");
  EXPECT_EQ(sqlValue(db, "SELECT state FROM sessions WHERE participant_id = 'S02'"), "running");
  const std::string s01_trials = sqlValue(db, "SELECT count(*) FROM trials t JOIN sessions n ON n.id = t.session_id "
                                              "WHERE n.participant_id = 'S01'");

  // the same command again: S01 skipped as it is, S02 resumed, the batch finished
  std::string command = "";
  for (const std::string& a : args) command += a + " ";
  const auto [code, out] = testing::runGlissadeOut(command);
  ASSERT_EQ(code, 0) << out;
  const nlohmann::json summary = nlohmann::json::parse(out);
  EXPECT_EQ(summary["skipped_participants"], 1);
  EXPECT_EQ(summary["participants"], 1);
  EXPECT_EQ(summary["resumed_sessions"], 1);
  EXPECT_EQ(sqlValue(db, "SELECT count(*) FROM sessions WHERE state = 'completed'"), "2");
  EXPECT_EQ(sqlValue(db, "SELECT count(*) FROM sessions"), "2");
  EXPECT_EQ(sqlValue(db, "SELECT count(*) FROM trials t JOIN sessions n ON n.id = t.session_id "
                         "WHERE n.participant_id = 'S01'"), s01_trials);
  EXPECT_EQ(sqlValue(db, "SELECT count(*) FROM trials WHERE state IN ('running', 'interrupted')"), "0");
  EXPECT_EQ(sqlValue(db, "PRAGMA integrity_check"), "ok");

  // and once more: nothing left to do, nothing changed
  const auto [again_code, again] = testing::runGlissadeOut(command);
  ASSERT_EQ(again_code, 0) << again;
  EXPECT_EQ(nlohmann::json::parse(again)["skipped_participants"], 2);
  EXPECT_EQ(nlohmann::json::parse(again)["trials"], 0);
  EXPECT_EQ(sqlValue(db, "SELECT count(*) FROM sessions"), "2");
}

// Every row of every table of a study database, as Python's sqlite3 reads it, with the ids
// replaced by what they point to (participant, ordinal, repetition) and the wall-clock times
// left out: two databases of the same participants' same runs print the same.
std::string studyContent(const std::string& db) {
  const std::string py = testing::testDirectory("content_") + "/content.py";
  std::ofstream(py) << R"py(
import sqlite3, sys
c = sqlite3.connect('file:' + sys.argv[1] + '?mode=ro', uri=True)
trial = {r[0]: r[1:] for r in c.execute(
    'SELECT t.id, s.participant_id, t.ordinal, t.state, t.started_sim FROM trials t '
    'JOIN sessions s ON s.id = t.session_id')}
session = {r[0]: r[1] for r in c.execute('SELECT id, participant_id FROM sessions')}
ref = {'trial_id': trial, 'replaces_trial_id': trial, 'session_id': session}
for table in ['participants', 'sessions', 'trials', 'target_times', 'events', 'answers', 'samples']:
    cols = [r[1] for r in c.execute('PRAGMA table_info(%s)' % table)]
    keep = [x for x in cols if not x.endswith('_utc') and x != 'id']
    rows = []
    for r in c.execute('SELECT %s FROM %s' % (','.join(keep), table)):
        rows.append(tuple(ref[k].get(v, v) if k in ref else v for k, v in zip(keep, r)))
    rows.sort(key=repr)
    print(table, len(rows), hash(repr(rows)) if table == 'samples' else '')
    if table != 'samples':
        for r in rows: print(' ', r)
)py";
  const auto [code, out] = testing::runShell("PYTHONHASHSEED=0 /usr/bin/python3 " + py + " '" + db + "' 2>&1");
  EXPECT_EQ(code, 0) << out;
  return out;
}

TEST(StudyCommand, AShardedSyntheticStudyMergesIntoTheUnshardedOne) {
  const std::string dir = testing::testDirectory("study_");
  const std::string common = "study ch1-study --synthetic 3 --seed 4 --timeout 30 ";
  ASSERT_EQ(testing::runGlissade(common + "--db " + dir + "/whole.sqlite").first, 0);
  for (const std::string k : {"1", "2"}) {
    const auto [code, out] = testing::runGlissadeOut(common + "--shard " + k + "/2 --db " + dir + "/s" + k + ".sqlite");
    ASSERT_EQ(code, 0) << out;
    EXPECT_EQ(nlohmann::json::parse(out)["participants"], k == "1" ? 1 : 2);
  }
  const auto [code, out] = testing::runGlissadeOut("merge " + dir + "/s2.sqlite " + dir + "/s1.sqlite --out " +
                                                   dir + "/merged.sqlite");
  ASSERT_EQ(code, 0) << out;
  const nlohmann::json merged = nlohmann::json::parse(out);
  EXPECT_EQ(merged["participants"], 3);
  EXPECT_EQ(merged["sources"].size(), 2u);
  const std::string whole = studyContent(dir + "/whole.sqlite");
  EXPECT_NE(whole.find("samples "), std::string::npos);
  EXPECT_EQ(studyContent(dir + "/merged.sqlite"), whole);
  // where each session came from, and the merged database reads as any other
  EXPECT_EQ(sqlValue(dir + "/merged.sqlite", "SELECT group_concat(source || ':' || source_session_id) FROM origins"),
            dir + "/s2.sqlite:1," + dir + "/s2.sqlite:2," + dir + "/s1.sqlite:1");
  EXPECT_EQ(sqlValue(dir + "/merged.sqlite", "SELECT count(*) FROM pragma_foreign_key_check"), "0");
  EXPECT_EQ(testing::runGlissade("export " + dir + "/merged.sqlite --csv " + dir + "/csv").first, 0);
  // and a batch run on the merged database goes on from there: nothing left to do
  const auto [again_code, again] = testing::runGlissadeOut(common + "--db " + dir + "/merged.sqlite");
  ASSERT_EQ(again_code, 0) << again;
  EXPECT_EQ(nlohmann::json::parse(again)["skipped_participants"], 3);
}

TEST(StudyCommand, MergeRefusesConflictsAndWritesNothing) {
  const std::string dir = testing::testDirectory("study_");
  const std::string a = dir + "/a.sqlite", b = dir + "/b.sqlite", out = dir + "/out.sqlite";
  ASSERT_EQ(testing::runGlissade("study ch1-study --synthetic 1 --timeout 20 --decimation 50 --db " + a).first, 0);
  ASSERT_EQ(testing::runGlissade("study ch1-study --synthetic 1 --seed 2 --timeout 20 --decimation 50 --db " + b).first, 0);
  // S01 twice: two different people under one id
  auto [code, err] = testing::runGlissade("merge " + a + " " + b + " --out " + out);
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find(b + ": participant: S01: expected a participant in one database only (" + a + " has them too"),
            std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(out));
  // an existing output, an input that is no study database, a shard count past the batch
  std::ofstream(dir + "/exists.sqlite") << "x";
  std::tie(code, err) = testing::runGlissade("merge " + a + " --out " + dir + "/exists.sqlite");
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find("expected a new file"), std::string::npos) << err;
  std::ofstream(dir + "/text.sqlite") << "not a database";
  std::tie(code, err) = testing::runGlissade("merge " + a + " " + dir + "/text.sqlite --out " + out);
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find(dir + "/text.sqlite"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(out));
  std::tie(code, err) = testing::runGlissade("study ch1-study --synthetic 2 --shard 3/3 --db " + dir + "/x.sqlite");
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find("--shard: 3/3: expected at most as many shards as --synthetic (2)"), std::string::npos) << err;
  std::tie(code, err) = testing::runGlissade("study ch1-study --participant P1 --shard 1/2 --db " + dir + "/x.sqlite");
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find("--shard: 1/2: expected with --synthetic"), std::string::npos) << err;
  // one database alone merges into a copy of itself
  std::tie(code, err) = testing::runGlissade("merge " + a + " --out " + out);
  EXPECT_EQ(code, 0) << err;
  EXPECT_EQ(studyContent(out), studyContent(a));
}

TEST(StudyCommand, BadArgumentsExitWithCodeTwo) {
  const std::string dir = testing::testDirectory("study_");
  auto [code, err] = testing::runGlissade("study ch3-study");
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find("--synthetic"), std::string::npos) << err;
  std::tie(code, err) = testing::runGlissade("study no-such-study --synthetic 1");
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find("no-such-study"), std::string::npos) << err;
  std::tie(code, err) = testing::runGlissade("study ch3-study --synthetic 0");
  EXPECT_EQ(code, 2);
  std::tie(code, err) = testing::runGlissade("export " + dir + "/none.sqlite --csv " + dir + "/out");
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find(dir + "/none.sqlite"), std::string::npos) << err;
  std::ofstream(dir + "/not-a-db.sqlite") << "hello";
  std::tie(code, err) = testing::runGlissade("replay " + dir + "/not-a-db.sqlite --trial 1");
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find("not-a-db.sqlite"), std::string::npos) << err;
  // the same participant of another batch (another seed) into one database
  const std::string db = dir + "/one.sqlite";
  ASSERT_EQ(testing::runGlissade("study ch3-study --synthetic 1 --timeout 20 --decimation 50 --db " + db).first, 0);
  std::tie(code, err) = testing::runGlissade("study ch3-study --synthetic 1 --seed 2 --timeout 20 --db " + db);
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find("S01 (synthetic (seed 1)): expected a participant of this batch (synthetic (seed 2))"),
            std::string::npos) << err;
  std::tie(code, err) = testing::runGlissade("replay " + db + " --trial 999");
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find("999"), std::string::npos) << err;
  // a trial recorded with a decimation cannot be replayed tick for tick
  std::tie(code, err) = testing::runGlissade("replay " + db + " --trial 1");
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find("every tick"), std::string::npos) << err;
}

}  // namespace
}  // namespace glissade
