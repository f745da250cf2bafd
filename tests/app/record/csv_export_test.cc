// The CSV export of a study database: read back with an RFC 4180 reader of the test's own and
// with Python's csv module, every value as recorded, texts with commas, quotes and newlines
// included; and the files it cannot read or write.
#include "record/csv_export.h"

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "app/test_files.h"
#include "record/record_error.h"
#include "record/sample_writer.h"
#include "record/study_database.h"

namespace glissade::record {
namespace {

// A parsed CSV file: its header and its records, each field looked up by column name.
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  const std::string& at(std::size_t row, const std::string& name) const {
    for (std::size_t c = 0; c < header.size(); ++c) {
      if (header[c] == name) return rows.at(row).at(c);
    }
    throw std::out_of_range("no column " + name);
  }
};

// Parses RFC 4180 text strictly: every record ends in CRLF; a quoted field may hold commas,
// CR, LF and doubled quotes; an unquoted one holds none of them. Malformed text fails the test.
CsvTable parseCsv(const std::string& text) {
  std::vector<std::vector<std::string>> records;
  std::vector<std::string> record;
  std::size_t i = 0;
  while (i < text.size()) {
    std::string field;
    if (text[i] == '"') {
      for (++i;; ++i) {
        if (i >= text.size()) {
          ADD_FAILURE() << "a quoted field runs to the end";
          return {};
        }
        if (text[i] == '"') {
          if (i + 1 < text.size() && text[i + 1] == '"') {
            field += '"';
            ++i;
          } else {
            ++i;
            break;
          }
        } else {
          field += text[i];
        }
      }
    } else {
      for (; i < text.size() && text[i] != ',' && text[i] != '\r' && text[i] != '\n'; ++i) {
        if (text[i] == '"') {
          ADD_FAILURE() << "a quote inside an unquoted field at byte " << i;
          return {};
        }
        field += text[i];
      }
    }
    record.push_back(field);
    if (i < text.size() && text[i] == ',') {
      ++i;
      continue;
    }
    if (text.compare(i, 2, "\r\n") != 0) {
      ADD_FAILURE() << "a record that does not end in CRLF at byte " << i;
      return {};
    }
    i += 2;
    records.push_back(record);
    record.clear();
  }
  CsvTable table;
  if (records.empty()) {
    ADD_FAILURE() << "no header";
    return table;
  }
  table.header = records.front();
  table.rows.assign(records.begin() + 1, records.end());
  for (const auto& row : table.rows) EXPECT_EQ(row.size(), table.header.size());
  return table;
}

CsvTable readCsv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in) << path;
  std::stringstream text;
  text << in.rdbuf();
  return parseCsv(text.str());
}

// A double read back from a field: strtod reads the shortest round-trip digits as the same
// double, and Inf and -Inf as the infinities.
double number(const std::string& field) {
  EXPECT_FALSE(field.empty());
  char* end = nullptr;
  const double value = std::strtod(field.c_str(), &end);
  EXPECT_EQ(*end, '\0') << "'" << field << "'";
  return value;
}

// Every text that a CSV could get wrong.
const std::string kNastyReason = "stopped, \"tired\"\nsecond line, with \"\"quotes\"\"\r\nand CRLF";
const std::string kNastyDetail = R"({"word": "red, \"blue\"", "ink": "green"})";

// The values of the recorded samples, all awkward for a text format.
const double kAwkward[] = {0.1,     1.0 / 3.0, -0.0,   5e-324, 1.7976931348623157e308,
                           -2.5e-17, 123456789.123456789, 6.02214076e23};

Sample awkwardSample(std::int64_t tick, int dof, int task_dim) {
  Sample s;
  s.tick = tick;
  s.t = tick * 0.002;
  s.dof = dof;
  for (int i = 0; i < dof; ++i) s.q[i] = kAwkward[(tick + i) % 8];
  s.task_dim = task_dim;
  for (int i = 0; i < task_dim; ++i) {
    s.V_WE_user[i] = kAwkward[(tick + i + 3) % 8];
    s.V_WE_executed[i] = -kAwkward[(tick + i + 5) % 8];
  }
  s.p_WE = {0.1 * tick, 0.2, 1.0 / (tick + 3)};
  s.min_clearance = tick == 0 ? std::numeric_limits<double>::infinity() : 0.25 / (tick + 1);
  s.status = tick % 2 == 0 ? "free" : "sliding";
  s.mode = "trtr";
  return s;
}

// A study of two participants: what the export must reproduce.
struct RecordedStudy {
  std::string path;
  std::int64_t completed = 0, aborted = 0, repeated = 0, repeat = 0, other = 0;
  std::vector<Sample> completed_samples, other_samples;
};

RecordedStudy recordStudy(const std::string& dir) {
  RecordedStudy study;
  study.path = dir + "/study.db";
  StudyDatabase db(study.path);
  db.addParticipant("P01", "has, a comma");
  db.addParticipant("P02");
  const std::int64_t s1 = db.startSession({"P01", "ch3-within", "cafe", "parts:\n  - a\n"});

  study.completed = db.startTrial({s1, 0, "shared-control", "trtr", true, 0, 0, 0.0});
  {
    SampleWriter writer(db, study.completed);
    for (int tick = 0; tick < 40; ++tick) {
      study.completed_samples.push_back(awkwardSample(tick, 6, 6));
      writer.add(study.completed_samples.back());
    }
    writer.flush();
  }
  db.addTargetTime(study.completed, {0, "shelf, top", 4.125});
  db.addTargetTime(study.completed, {1, "bin", 12.5});
  db.addEvent(study.completed, {0.75, "stroop_word", kNastyDetail});
  db.addEvent(study.completed, {1.25, "contact", ""});
  db.finishTrial(study.completed, TrialState::kCompleted, 12.5,
                 {12.5, 2, 17, 0.1, 1.0 / 3.0, 0.8});

  study.aborted = db.startTrial({s1, 1, "manual", "off", false, 0, 1, 0.0});
  TrialMetrics partial;
  partial.contacts = 4;
  partial.stuck_time = 2.0;
  partial.path_length = 0.5;
  db.finishTrial(study.aborted, TrialState::kAborted, 3.0, partial, kNastyReason);

  study.repeated = db.startTrial({s1, 1, "vsd", "vsd", false, 1, 2, 0.0});
  study.repeat = db.repeatTrial(study.repeated, "gamepad detached, \"twice\"", 0.0);
  db.finishTrial(study.repeat, TrialState::kCompleted, 9.0, {9.0, 0, 3, 0.0, 0.75, {}});

  db.recordAnswer({s1, 1, "manual", "tlx.effort", 15, ""});
  db.recordAnswer({s1, 1, "manual", "comment, free", -3, ""});
  db.endSession(s1, SessionState::kCompleted);

  // the second participant's arm has 3 joints and a 3-D task: NULL columns
  const std::int64_t s2 = db.startSession({"P02", "ch3-within", "cafe", ""});
  study.other = db.startTrial({s2, 0, "shared-control", "qp", false, 0, 0, 0.0});
  {
    SampleWriter writer(db, study.other);
    for (int tick = 0; tick < 7; ++tick) {
      study.other_samples.push_back(awkwardSample(tick, 3, 3));
      writer.add(study.other_samples.back());
    }
  }
  return study;
}

TEST(CsvExport, WritesTidyFilesThatReadBackExactly) {
  const std::string dir = glissade::testing::testDirectory("record_");
  const RecordedStudy study = recordStudy(dir);
  const std::string out = dir + "/csv";
  const std::vector<CsvFile> files = exportCsv(study.path, out);

  std::map<std::string, std::int64_t> rows;
  for (const CsvFile& f : files) rows[std::filesystem::path(f.path).filename().string()] = f.rows;
  EXPECT_EQ(rows, (std::map<std::string, std::int64_t>{{"answers.csv", 2},
                                                        {"events.csv", 2},
                                                        {"participants.csv", 2},
                                                        {"samples.csv", 47},
                                                        {"sessions.csv", 2},
                                                        {"target_times.csv", 2},
                                                        {"trials.csv", 5}}));

  // trials: one row per trial, with its participant and session, NULL as empty
  const CsvTable trials = readCsv(out + "/trials.csv");
  ASSERT_EQ(trials.rows.size(), 5u);
  EXPECT_EQ(trials.header.front(), "participant");
  EXPECT_EQ(trials.at(0, "participant"), "P01");
  EXPECT_EQ(trials.at(0, "trial"), std::to_string(study.completed));
  EXPECT_EQ(trials.at(0, "condition"), "shared-control");
  EXPECT_EQ(trials.at(0, "practice"), "1");
  EXPECT_EQ(trials.at(0, "state"), "completed");
  EXPECT_EQ(number(trials.at(0, "completion_time")), 12.5);
  EXPECT_EQ(trials.at(0, "contacts"), "2");
  EXPECT_EQ(trials.at(0, "activations"), "17");
  EXPECT_EQ(number(trials.at(0, "stuck_time")), 0.1);
  EXPECT_EQ(number(trials.at(0, "path_length")), 1.0 / 3.0);
  EXPECT_EQ(number(trials.at(0, "stroop_score")), 0.8);
  EXPECT_EQ(trials.at(0, "protocol"), "ch3-within");
  EXPECT_EQ(trials.at(1, "state"), "aborted");
  EXPECT_EQ(trials.at(1, "reason"), kNastyReason);
  EXPECT_EQ(trials.at(1, "completion_time"), "");
  EXPECT_EQ(trials.at(1, "stroop_score"), "");
  EXPECT_EQ(trials.at(2, "state"), "repeated");
  EXPECT_EQ(trials.at(2, "reason"), "gamepad detached, \"twice\"");
  EXPECT_EQ(trials.at(3, "replaces_trial"), std::to_string(study.repeated));
  EXPECT_EQ(trials.at(3, "ordinal"), "2");
  EXPECT_EQ(trials.at(4, "participant"), "P02");
  EXPECT_EQ(trials.at(4, "state"), "running");
  EXPECT_EQ(trials.at(4, "contacts"), "");

  // samples: every double as recorded, the missing joints and components empty
  const CsvTable samples = readCsv(out + "/samples.csv");
  ASSERT_EQ(samples.rows.size(), 47u);
  const char* twist[] = {"vx", "vy", "vz", "wx", "wy", "wz"};
  for (std::size_t r = 0; r < samples.rows.size(); ++r) {
    const bool first = r < study.completed_samples.size();
    const Sample& s = first ? study.completed_samples[r]
                            : study.other_samples[r - study.completed_samples.size()];
    SCOPED_TRACE("row " + std::to_string(r));
    EXPECT_EQ(samples.at(r, "participant"), first ? "P01" : "P02");
    EXPECT_EQ(samples.at(r, "trial"), std::to_string(first ? study.completed : study.other));
    EXPECT_EQ(samples.at(r, "tick"), std::to_string(s.tick));
    EXPECT_EQ(number(samples.at(r, "t")), s.t);
    for (int i = 0; i < kSampleMaxDof; ++i) {
      const std::string& field = samples.at(r, "q" + std::to_string(i + 1));
      if (i < s.dof) {
        EXPECT_EQ(number(field), s.q[i]);  // -0 reads back as 0: SQLite keeps no -0
      } else {
        EXPECT_EQ(field, "");
      }
    }
    for (int i = 0; i < kSampleMaxTaskDim; ++i) {
      const std::string& user = samples.at(r, std::string("user_") + twist[i]);
      const std::string& exec = samples.at(r, std::string("exec_") + twist[i]);
      if (i < s.task_dim) {
        EXPECT_EQ(number(user), s.V_WE_user[i]);
        EXPECT_EQ(number(exec), s.V_WE_executed[i]);
      } else {
        EXPECT_EQ(user, "");
        EXPECT_EQ(exec, "");
      }
    }
    EXPECT_EQ(number(samples.at(r, "ee_x")), s.p_WE[0]);
    EXPECT_EQ(number(samples.at(r, "ee_z")), s.p_WE[2]);
    EXPECT_EQ(number(samples.at(r, "min_clearance")), s.min_clearance);
    EXPECT_EQ(samples.at(r, "status"), s.status);
    EXPECT_EQ(samples.at(r, "mode"), s.mode);
  }
  EXPECT_EQ(samples.at(0, "min_clearance"), "Inf");

  const CsvTable events = readCsv(out + "/events.csv");
  ASSERT_EQ(events.rows.size(), 2u);
  EXPECT_EQ(events.at(0, "kind"), "stroop_word");
  EXPECT_EQ(events.at(0, "detail"), kNastyDetail);
  EXPECT_EQ(number(events.at(0, "t")), 0.75);
  EXPECT_EQ(events.at(1, "detail"), "{}");

  const CsvTable targets = readCsv(out + "/target_times.csv");
  ASSERT_EQ(targets.rows.size(), 2u);
  EXPECT_EQ(targets.at(0, "name"), "shelf, top");
  EXPECT_EQ(number(targets.at(0, "time")), 4.125);
  EXPECT_EQ(targets.at(1, "target"), "1");

  const CsvTable answers = readCsv(out + "/answers.csv");
  ASSERT_EQ(answers.rows.size(), 2u);
  EXPECT_EQ(answers.at(0, "item"), "comment, free");
  EXPECT_EQ(answers.at(0, "value"), "-3");
  EXPECT_EQ(answers.at(1, "item"), "tlx.effort");
  EXPECT_EQ(answers.at(1, "participant"), "P01");

  const CsvTable participants = readCsv(out + "/participants.csv");
  EXPECT_EQ(participants.at(0, "note"), "has, a comma");
  const CsvTable sessions = readCsv(out + "/sessions.csv");
  EXPECT_EQ(sessions.at(0, "state"), "completed");
  EXPECT_EQ(sessions.at(1, "state"), "running");
}

TEST(CsvExport, PythonsCsvModuleReadsTheSameValues) {
  const char* python = "/usr/bin/python3";
  // python3 comes with python3-scipy (scripts/install-deps): its absence is a failure
  ASSERT_EQ(access(python, X_OK), 0) << python << " is not installed (apt-get install python3)";
  const std::string dir = glissade::testing::testDirectory("record_");
  const RecordedStudy study = recordStudy(dir);
  const std::string out = dir + "/csv";
  exportCsv(study.path, out);

  // the script checks each file's shape and prints what the test compares, texts in hex
  const std::string script = dir + "/check.py";
  std::ofstream(script) << R"py(import csv, math, sys
out = sys.argv[1]
for name in ["participants", "sessions", "trials", "target_times", "events", "answers", "samples"]:
    with open(f"{out}/{name}.csv", newline="") as f:
        rows = list(csv.DictReader(f, strict=True))
    print(name, len(rows))
    if name == "trials":
        for row in rows:
            print("reason", row["reason"].encode().hex())
    if name == "events":
        for row in rows:
            print("detail", row["detail"].encode().hex())
    if name == "samples":
        numeric = [k for k in rows[0] if k not in ("participant", "status", "mode")]
        values = [float(row[k]) for row in rows for k in numeric if row[k] != ""]
        print("numbers", len(values), "infinite", sum(math.isinf(v) for v in values))
        print("q1", float(rows[1]["q1"]).hex())
)py";
  const std::string command = std::string(python) + " " + script + " " + out;
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) {
    output.append(buffer, n);
  }
  ASSERT_EQ(pclose(pipe), 0) << command << "\n" << output;

  auto hex = [](const std::string& text) {
    std::string h;
    char byte[3];
    for (unsigned char c : text) {
      std::snprintf(byte, sizeof byte, "%02x", c);
      h += byte;
    }
    return h;
  };
  // numbers: t, q1..q6, 12 twist components, ee 3, clearance per 6-joint sample (40 of them);
  // t, q1..q3, 6, 3 and 1 per 3-joint sample (7); tick, session and trial in every row; the
  // clearance of each trial's first tick is infinite
  const int numbers = 40 * (1 + 6 + 12 + 3 + 1 + 3) + 7 * (1 + 3 + 6 + 3 + 1 + 3);
  char q1[64];
  std::snprintf(q1, sizeof q1, "%a", study.completed_samples[1].q[0]);  // as float.hex()
  const std::string expected =
      "participants 2\nsessions 2\ntrials 5\nreason \nreason " + hex(kNastyReason) +
      "\nreason " + hex("gamepad detached, \"twice\"") + "\nreason \nreason \n" +
      "target_times 2\nevents 2\ndetail " + hex(kNastyDetail) + "\ndetail " + hex("{}") +
      "\nanswers 2\nsamples 47\nnumbers " + std::to_string(numbers) + " infinite 2\nq1 " + q1 +
      "\n";
  EXPECT_EQ(output, expected);
}

TEST(CsvExport, FilesItCannotReadOrWriteGiveARecordErrorNamingThem) {
  const std::string dir = glissade::testing::testDirectory("record_");
  const std::string missing = dir + "/missing.db";
  try {
    exportCsv(missing, dir + "/csv");
    FAIL() << "exported " << missing;
  } catch (const RecordError& e) {
    EXPECT_EQ(e.path(), missing);
    EXPECT_EQ(e.code() & 0xff, SQLITE_CANTOPEN) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(missing));  // an export creates no database

  const std::string other = dir + "/other.db";
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(other.c_str(), &raw), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(raw, "CREATE TABLE x (y)", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(raw);
  try {
    exportCsv(other, dir + "/csv");
    FAIL() << "exported " << other;
  } catch (const RecordError& e) {
    EXPECT_EQ(e.path(), other);
    EXPECT_NE(std::string(e.what()).find("not a glissade study database"), std::string::npos);
  }

  // an output directory under a plain file cannot be made, not even by root
  const RecordedStudy study = recordStudy(dir);
  const std::string out = dir + "/participant-notes.txt/csv";
  std::ofstream(dir + "/participant-notes.txt") << "notes\n";
  try {
    exportCsv(study.path, out);
    FAIL() << "exported into " << out;
  } catch (const RecordError& e) {
    EXPECT_EQ(e.path(), out);
  }
}

}  // namespace
}  // namespace glissade::record
