// The study report, from a database built here with the record's own API: 13 participants of
// the ch3 protocol with known times, contacts, Stroop scores and answers, a missing condition,
// an aborted trial, a repeated one, two repetitions, a participant over two sessions and
// practice trials that must not count. Every table number is checked against a computation of
// the test's own (means and SDs by hand), every test against statistics.h called on pairs the
// test builds itself, then the files: the SVGs parse as XML, stats.json parses and holds the
// same numbers, report.md embeds the figures. And the inputs that are not a study.
#include "analysis/study_report.h"

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/test_files.h"
#include "cli/analyze_command.h"
#include "glissade/io/input_error.h"
#include "record/study_database.h"
#include "record/study_query.h"

namespace glissade::analysis {
namespace {

using record::StudyDatabase;
using record::TrialMetrics;
using record::TrialStart;
using record::TrialState;

// condition -> participant -> value: what the test expects, built beside the database
using Values = std::map<std::string, std::map<std::string, double>>;

const std::vector<std::string> kFull = {"tr-tr", "tt-rr", "vsd"};  // ch3 part 0, in order
const std::vector<std::string> kPartial = {"tr-tr", "stop"};        // ch3 part 1
const std::vector<std::string> kItems = {"quead_01", "quead_03", "quead_09", "quead_11",
                                         "quead_13"};

// The study as the test knows it.
struct Expected {
  std::vector<std::string> participants;  // P01..P13
  Values full_time, full_contacts;
  Values partial_time, partial_contacts, partial_stroop;
  std::map<std::string, Values> likert;   // item -> condition -> participant -> score
};

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string ch3ProtocolText() {
  return readText(std::string(GLISSADE_TEST_ASSET_DIR) + "/studies/ch3-study.yaml");
}

// Plays a study into `path`: what a study session would record, and what the test expects.
Expected buildStudy(const std::string& path) {
  Expected e;
  StudyDatabase db(path);
  const std::string protocol = ch3ProtocolText();
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> base(40.0, 120.0);
  std::uniform_real_distribution<double> factor(0.6, 1.0);
  std::uniform_int_distribution<int> contacts(0, 4);
  std::uniform_int_distribution<int> score(1, 7);

  for (int i = 1; i <= 13; ++i) {
    char id[8];
    std::snprintf(id, sizeof id, "P%02d", i);
    const std::string p = id;
    e.participants.push_back(p);
    db.addParticipant(p);
    std::int64_t session = db.startSession({p, "ch3-study", "hash", protocol});
    int ordinal = 0;
    // one trial started and finished; the trial's id
    const auto trial = [&](int part, const std::string& condition, bool practice, int repetition,
                           std::optional<double> time, int n_contacts,
                           std::optional<double> stroop, TrialState state) {
      const std::int64_t t = db.startTrial(
          TrialStart{session, part, condition, condition, practice, repetition, ordinal++, 0.0});
      TrialMetrics m;
      m.completion_time = time;
      m.contacts = n_contacts;
      m.stroop_score = stroop;
      db.finishTrial(t, state, time.value_or(30.0), m,
                     state == TrialState::kAborted ? "the participant gave up" : "");
      return t;
    };

    // part 0, full task: tr-tr fastest, tt-rr slowest, vsd between, around a personal base
    const double b = base(rng);
    const std::map<std::string, double> times = {
        {"tr-tr", b * 0.75 * factor(rng)}, {"tt-rr", b * 1.4 * factor(rng)},
        {"vsd", b * factor(rng)}};
    for (const std::string& c : kFull) {
      // a practice run before each condition, far off the real times: it must not count
      trial(0, c, true, 0, 5000.0, 9, std::nullopt, TrialState::kCompleted);
      if (p == "P04" && c == "vsd") continue;  // never ran vsd: a missing value
      const int n = contacts(rng);
      if (p == "P07" && c == "tt-rr") {
        // aborted: a missing value, its contacts do not count either
        trial(0, c, false, 0, std::nullopt, n, std::nullopt, TrialState::kAborted);
      } else if (p == "P09" && c == "tr-tr") {
        // completed, then repeated (the experimenter saw a fault): the repetition counts
        const std::int64_t first = trial(0, c, false, 0, 999.0, 7, std::nullopt,
                                         TrialState::kCompleted);
        const std::int64_t again = db.repeatTrial(first, "the gamepad disconnected", 0.0);
        TrialMetrics m;
        m.completion_time = times.at(c);
        m.contacts = n;
        db.finishTrial(again, TrialState::kCompleted, times.at(c), m);
        e.full_time[c][p] = times.at(c);
        e.full_contacts[c][p] = n;
      } else if (p == "P12" && c == "tr-tr") {
        // two repetitions: their mean counts
        const int n2 = contacts(rng);
        trial(0, c, false, 0, times.at(c), n, std::nullopt, TrialState::kCompleted);
        trial(0, c, false, 1, times.at(c) + 10.0, n2, std::nullopt, TrialState::kCompleted);
        e.full_time[c][p] = (times.at(c) + times.at(c) + 10.0) / 2.0;
        e.full_contacts[c][p] = (n + n2) / 2.0;
      } else {
        trial(0, c, false, 0, times.at(c), n, std::nullopt, TrialState::kCompleted);
        e.full_time[c][p] = times.at(c);
        e.full_contacts[c][p] = n;
      }
      // the questionnaire after the condition; P05 left the last item of vsd unanswered
      for (const std::string& item : kItems) {
        if (p == "P05" && c == "vsd" && item == "quead_13") continue;
        const int value = score(rng);
        db.recordAnswer({session, 0, c, item, value, ""});
        e.likert[item][c][p] = value;
      }
    }
    if (p == "P01") db.recordAnswer({session, 0, "", "quead_01", 4, ""});  // a part-level answer

    // P13 stops after part 0 and comes back in a second session for part 1
    if (p == "P13") {
      db.endSession(session, record::SessionState::kAborted);
      session = db.startSession({p, "ch3-study", "hash", protocol});
      ordinal = 0;
    }

    // part 1, partial task with Stroop scores: only P01 and P02 ran `stop`
    for (const std::string& c : kPartial) {
      if (c == "stop" && p != "P01" && p != "P02") continue;
      const double t = (c == "tr-tr" ? 0.3 : 1.2) * b;
      const int n = contacts(rng);
      const double stroop = static_cast<double>(contacts(rng) * 2 + 1);
      trial(1, c, false, 0, t, n, stroop, TrialState::kCompleted);
      e.partial_time[c][p] = t;
      e.partial_contacts[c][p] = n;
      e.partial_stroop[c][p] = stroop;
    }
    db.endSession(session, record::SessionState::kCompleted);
  }
  return e;
}

// The arithmetic mean and sample SD, by hand.
double handMean(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

double handSd(const std::vector<double>& v) {
  const double mean = handMean(v);
  double squares = 0.0;
  for (double x : v) squares += (x - mean) * (x - mean);
  return std::sqrt(squares / static_cast<double>(v.size() - 1));
}

std::vector<double> valuesOf(const std::map<std::string, double>& by_participant) {
  std::vector<double> v;
  for (const auto& [p, x] : by_participant) v.push_back(x);
  return v;
}

const StudyTest* findTest(const PartReport& part, const std::string& name,
                          const std::vector<std::string>& conditions, Alternative alternative) {
  for (const StudyTest& t : part.tests) {
    if (t.name == name && t.conditions == conditions && t.alternative == alternative) return &t;
  }
  return nullptr;
}

void expectSameResult(const TestResult& expected, const TestResult& actual) {
  EXPECT_EQ(expected.test, actual.test);
  EXPECT_NEAR(expected.statistic, actual.statistic, 1e-12);
  EXPECT_NEAR(expected.p_value, actual.p_value, 1e-15);
  EXPECT_EQ(expected.method, actual.method);
  EXPECT_NEAR(expected.effect_size, actual.effect_size, 1e-12);
  EXPECT_EQ(expected.effect_name, actual.effect_name);
  EXPECT_EQ(expected.n, actual.n);
}

// Whether Python's XML parser reads every file.
bool parseAsXml(const std::vector<std::string>& paths) {
  std::string command =
      "/usr/bin/python3 -c \"import xml.dom.minidom,sys; "
      "[xml.dom.minidom.parse(f) for f in sys.argv[1:]]\"";
  for (const std::string& p : paths) command += " '" + p + "'";
  return std::system(command.c_str()) == 0;
}

// The study, built once for all tests of the suite.
class StudyReportTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // one directory per process: ctest runs the suite's tests in parallel processes
    dir_ = new std::string(::testing::TempDir() + "/study_report_suite_" +
                           std::to_string(::getpid()));
    std::filesystem::remove_all(*dir_);
    std::filesystem::create_directories(*dir_);
    path_ = new std::string(*dir_ + "/study.db");
    expected_ = new Expected(buildStudy(*path_));
    report_ = new StudyReport(analyzeStudy(*path_));
  }
  static void TearDownTestSuite() {
    std::filesystem::remove_all(*dir_);
    delete report_;
    delete expected_;
    delete path_;
    delete dir_;
  }

  static std::string* dir_;
  static std::string* path_;
  static Expected* expected_;
  static StudyReport* report_;
};

std::string* StudyReportTest::dir_ = nullptr;
std::string* StudyReportTest::path_ = nullptr;
Expected* StudyReportTest::expected_ = nullptr;
StudyReport* StudyReportTest::report_ = nullptr;

TEST_F(StudyReportTest, PartsConditionsAndParticipantsComeFromTheProtocol) {
  ASSERT_EQ(report_->parts.size(), 2u);
  EXPECT_EQ(report_->protocol_name, "ch3-study");
  EXPECT_EQ(report_->participants, 13);
  EXPECT_EQ(report_->sessions, 14);  // P13 came twice
  EXPECT_EQ(report_->scale_points, 7);
  const PartReport& full = report_->parts[0];
  EXPECT_EQ(full.results.name, "full-task");
  EXPECT_EQ(full.results.conditions, kFull);
  EXPECT_EQ(full.results.items, kItems);
  EXPECT_EQ(full.results.participants, expected_->participants);
  const PartReport& partial = report_->parts[1];
  EXPECT_EQ(partial.results.name, "partial-task");
  EXPECT_EQ(partial.results.conditions, kPartial);
  EXPECT_TRUE(partial.results.items.empty());
  EXPECT_EQ(partial.results.participants, expected_->participants);
  // the part-level answer is said, not dropped
  bool noted = false;
  for (const std::string& note : report_->notes) {
    noted = noted || note.find("1 answers without a condition") != std::string::npos;
  }
  EXPECT_TRUE(noted);
}

TEST_F(StudyReportTest, CountingRuleLeavesOutPracticeAbortedAndRepeatedTrials) {
  const PartReport& full = report_->parts[0];
  const auto cellOf = [&](const std::string& p, const std::string& c) {
    const auto pi =
        std::find(full.results.participants.begin(), full.results.participants.end(), p) -
        full.results.participants.begin();
    return full.results.cells[pi][conditionIndex(full.results, c)];
  };
  EXPECT_FALSE(cellOf("P04", "vsd").completion_time.has_value());
  EXPECT_FALSE(cellOf("P07", "tt-rr").completion_time.has_value());
  EXPECT_FALSE(cellOf("P07", "tt-rr").contacts.has_value());
  EXPECT_EQ(cellOf("P07", "tt-rr").unfinished_trials, 1);
  EXPECT_EQ(cellOf("P09", "tr-tr").repeated_trials, 1);
  EXPECT_EQ(cellOf("P09", "tr-tr").completed_trials, 1);
  EXPECT_EQ(*cellOf("P09", "tr-tr").completion_time, expected_->full_time["tr-tr"]["P09"]);
  EXPECT_EQ(cellOf("P12", "tr-tr").completed_trials, 2);
  EXPECT_DOUBLE_EQ(*cellOf("P12", "tr-tr").completion_time, expected_->full_time["tr-tr"]["P12"]);
  // every value present is the expected one, and no practice time (5000 s) came through
  for (std::size_t p = 0; p < full.results.participants.size(); ++p) {
    for (std::size_t c = 0; c < kFull.size(); ++c) {
      const auto& values = expected_->full_time[kFull[c]];
      const auto it = values.find(full.results.participants[p]);
      const auto& got = full.results.cells[p][c].completion_time;
      ASSERT_EQ(got.has_value(), it != values.end());
      if (got) {
        EXPECT_DOUBLE_EQ(*got, it->second);
      }
    }
  }
}

TEST_F(StudyReportTest, Table32MatchesAHandComputation) {
  const auto check = [](const PartReport& part, const std::vector<std::string>& conditions,
                        Values& time, Values& contacts, Values* stroop) {
    ASSERT_EQ(part.conditions.size(), conditions.size());
    for (std::size_t c = 0; c < conditions.size(); ++c) {
      SCOPED_TRACE(part.results.name + " " + conditions[c]);
      const ConditionSummary& s = part.conditions[c];
      EXPECT_EQ(s.name, conditions[c]);
      const std::vector<double> t = valuesOf(time[conditions[c]]);
      EXPECT_EQ(s.completion_time.n, static_cast<int>(t.size()));
      EXPECT_NEAR(*s.completion_time.mean, handMean(t), 1e-12);
      if (t.size() >= 2) {
        EXPECT_NEAR(*s.completion_time.sd, handSd(t), 1e-12);
      }
      const std::vector<double> k = valuesOf(contacts[conditions[c]]);
      EXPECT_EQ(s.contacts.n, static_cast<int>(k.size()));
      EXPECT_NEAR(*s.contacts.mean, handMean(k), 1e-12);
      if (stroop != nullptr) {
        const std::vector<double> st = valuesOf((*stroop)[conditions[c]]);
        EXPECT_EQ(s.stroop_score.n, static_cast<int>(st.size()));
        EXPECT_NEAR(*s.stroop_score.mean, handMean(st), 1e-12);
        if (st.size() >= 2) {
          EXPECT_NEAR(*s.stroop_score.sd, handSd(st), 1e-12);
        }
      } else {
        EXPECT_EQ(s.stroop_score.n, 0);
      }
    }
  };
  check(report_->parts[0], kFull, expected_->full_time, expected_->full_contacts, nullptr);
  check(report_->parts[1], kPartial, expected_->partial_time, expected_->partial_contacts,
        &expected_->partial_stroop);
  EXPECT_EQ(report_->parts[0].conditions[2].completion_time.n, 12);  // P04 missing vsd
  EXPECT_EQ(report_->parts[0].conditions[1].completion_time.n, 12);  // P07 aborted tt-rr
  EXPECT_FALSE(report_->parts[0].has_stroop);
  EXPECT_TRUE(report_->parts[1].has_stroop);
}

TEST_F(StudyReportTest, Table33MatchesAHandComputation) {
  const PartReport& full = report_->parts[0];
  for (std::size_t c = 0; c < kFull.size(); ++c) {
    SCOPED_TRACE(kFull[c]);
    const ConditionSummary& s = full.conditions[c];
    ASSERT_EQ(s.likert.size(), kItems.size());
    std::map<std::string, std::vector<double>> by_participant;
    for (std::size_t i = 0; i < kItems.size(); ++i) {
      const std::vector<double> v = valuesOf(expected_->likert[kItems[i]][kFull[c]]);
      EXPECT_EQ(s.likert[i].n, static_cast<int>(v.size()));
      EXPECT_NEAR(*s.likert[i].mean, handMean(v), 1e-12);
      for (const auto& [p, x] : expected_->likert[kItems[i]][kFull[c]]) {
        by_participant[p].push_back(x);
      }
    }
    // overall: the mean over participants of each one's mean over the items answered
    std::vector<double> overall;
    for (const auto& [p, v] : by_participant) overall.push_back(handMean(v));
    EXPECT_EQ(s.likert_overall.n, static_cast<int>(overall.size()));
    EXPECT_NEAR(*s.likert_overall.mean, handMean(overall), 1e-12);
    EXPECT_NEAR(*s.likert_overall.sd, handSd(overall), 1e-12);
  }
  EXPECT_EQ(full.conditions[2].likert[4].n, 11);  // vsd quead_13: not P04 (no vsd), not P05
}

TEST_F(StudyReportTest, Fig38PercentagesAreRelativeToTheFirstCondition) {
  const PartReport& full = report_->parts[0];
  ASSERT_TRUE(full.relative.has_value());
  const RelativeTimes& rel = *full.relative;
  EXPECT_EQ(rel.reference, "tr-tr");
  EXPECT_EQ(rel.conditions, (std::vector<std::string>{"tt-rr", "vsd"}));
  auto& time = expected_->full_time;
  for (std::size_t c = 0; c < rel.conditions.size(); ++c) {
    std::vector<double> percents;
    for (std::size_t p = 0; p < rel.participants.size(); ++p) {
      const std::string& id = rel.participants[p];
      const bool both = time["tr-tr"].count(id) && time[rel.conditions[c]].count(id);
      ASSERT_EQ(rel.percent[p][c].has_value(), both) << id;
      if (!both) continue;
      const double expected =
          100.0 * (time[rel.conditions[c]][id] - time["tr-tr"][id]) / time["tr-tr"][id];
      EXPECT_NEAR(*rel.percent[p][c], expected, 1e-10) << id;
      percents.push_back(expected);
    }
    EXPECT_EQ(rel.summary[c].n, static_cast<int>(percents.size()));
    EXPECT_NEAR(*rel.summary[c].mean, handMean(percents), 1e-10);
    EXPECT_NEAR(*rel.summary[c].sd, handSd(percents), 1e-10);
    const double ref_mean = handMean(valuesOf(time["tr-tr"]));
    EXPECT_NEAR(*rel.percent_of_means[c],
                100.0 * (handMean(valuesOf(time[rel.conditions[c]])) - ref_mean) / ref_mean, 1e-10);
  }
  // the partial task's two conditions: stop relative to tr-tr for P01 and P02 only
  const RelativeTimes& partial = *report_->parts[1].relative;
  EXPECT_EQ(partial.summary[0].n, 2);
}

TEST_F(StudyReportTest, TestsMatchStatisticsOnPairsBuiltHere) {
  const PartReport& full = report_->parts[0];
  auto& time = expected_->full_time;

  // Friedman on the 11 participants with all three conditions
  std::vector<std::vector<double>> blocks;
  for (const std::string& p : expected_->participants) {
    if (time["tr-tr"].count(p) && time["tt-rr"].count(p) && time["vsd"].count(p)) {
      blocks.push_back({time["tr-tr"][p], time["tt-rr"][p], time["vsd"][p]});
    }
  }
  ASSERT_EQ(blocks.size(), 11u);
  const StudyTest* f = findTest(full, "Friedman", kFull, Alternative::kTwoSided);
  ASSERT_NE(f, nullptr);
  ASSERT_TRUE(f->result.has_value()) << f->skipped;
  EXPECT_EQ(f->participants, 11);
  expectSameResult(friedman(blocks), *f->result);

  // every pair, both alternatives, paired and independent
  int checked = 0;
  for (std::size_t a = 0; a < kFull.size(); ++a) {
    for (std::size_t b = a + 1; b < kFull.size(); ++b) {
      std::vector<double> x;
      std::vector<double> y;
      for (const std::string& p : expected_->participants) {
        if (time[kFull[a]].count(p) && time[kFull[b]].count(p)) {
          x.push_back(time[kFull[a]][p]);
          y.push_back(time[kFull[b]][p]);
        }
      }
      const std::vector<double> xa = valuesOf(time[kFull[a]]);
      const std::vector<double> yb = valuesOf(time[kFull[b]]);
      for (const Alternative alt : {Alternative::kTwoSided, Alternative::kLess}) {
        SCOPED_TRACE(kFull[a] + " vs " + kFull[b] + " " + toString(alt));
        const std::vector<std::string> pair = {kFull[a], kFull[b]};
        const StudyTest* sign = findTest(full, "sign test", pair, alt);
        const StudyTest* wilcoxon = findTest(full, "Wilcoxon signed-rank", pair, alt);
        const StudyTest* mann = findTest(full, "Mann-Whitney U", pair, alt);
        ASSERT_TRUE(sign && wilcoxon && mann);
        ASSERT_TRUE(sign->result && wilcoxon->result && mann->result);
        expectSameResult(signTest(x, y, alt), *sign->result);
        expectSameResult(wilcoxonSignedRank(x, y, alt), *wilcoxon->result);
        expectSameResult(mannWhitneyU(xa, yb, alt), *mann->result);
        EXPECT_EQ(sign->participants, static_cast<int>(x.size()));
        EXPECT_TRUE(sign->paired);
        EXPECT_FALSE(mann->paired);
        EXPECT_EQ(mann->participants, static_cast<int>(xa.size() + yb.size()));
        checked += 3;
      }
    }
  }
  EXPECT_EQ(checked, 18);
  EXPECT_EQ(full.tests.size(), 19u);  // Friedman and 3 pairs x 3 tests x 2 alternatives
  // tr-tr is faster than tt-rr for everyone here: the one-sided sign test says so
  const StudyTest* faster = findTest(full, "sign test", {"tr-tr", "tt-rr"}, Alternative::kLess);
  EXPECT_LT(faster->result->p_value, 0.01);
}

TEST_F(StudyReportTest, TestsWithTooFewParticipantsAreSkippedWithTheReason) {
  const PartReport& partial = report_->parts[1];
  ASSERT_EQ(partial.tests.size(), 7u);  // Friedman and 1 pair x 3 tests x 2 alternatives
  for (const StudyTest& t : partial.tests) {
    SCOPED_TRACE(t.name + " " + toString(t.alternative));
    EXPECT_FALSE(t.result.has_value());
    EXPECT_FALSE(t.skipped.empty());
  }
  EXPECT_NE(findTest(partial, "Friedman", kPartial, Alternative::kTwoSided)->skipped.find(
                "needs at least 3"),
            std::string::npos);
  EXPECT_NE(findTest(partial, "sign test", kPartial, Alternative::kLess)
                ->skipped.find("only 2 participants have a completion time under both"),
            std::string::npos);
  EXPECT_NE(findTest(partial, "Mann-Whitney U", kPartial, Alternative::kLess)
                ->skipped.find("tr-tr has 13 completion times and stop has 2;"),
            std::string::npos);
}

TEST_F(StudyReportTest, WritesTheReportTheFiguresAndStatsJson) {
  const std::string out = *dir_ + "/report";
  writeStudyReport(*report_, out);
  const std::vector<std::string> files = reportFiles(*report_);
  std::vector<std::string> svgs;
  for (const std::string& f : files) {
    EXPECT_TRUE(std::filesystem::is_regular_file(out + "/" + f)) << f;
    if (f.size() > 4 && f.compare(f.size() - 4, 4, ".svg") == 0) svgs.push_back(out + "/" + f);
  }
  // full task: times, relative, 3 pairs, likert; partial: times, relative, 1 pair
  EXPECT_EQ(svgs.size(), 9u);
  EXPECT_TRUE(parseAsXml(svgs));

  // report.md: the tables with the hand-computed numbers, every figure embedded
  const std::string md = readText(out + "/report.md");
  for (const std::string& f : files) {
    if (f.compare(0, 4, "fig-") == 0) {
      EXPECT_NE(md.find("](" + f + ")"), std::string::npos) << f;
    }
  }
  for (const std::string& c : kFull) {
    const std::vector<double> t = valuesOf(expected_->full_time[c]);
    char line[160];
    std::snprintf(line, sizeof line, "| %s | %zu | %.2f | %.2f |", c.c_str(), t.size(),
                  handMean(t), handSd(t));
    EXPECT_NE(md.find(line), std::string::npos) << line;
  }
  EXPECT_NE(md.find("Table 3.2"), std::string::npos);
  EXPECT_NE(md.find("Table 3.3"), std::string::npos);
  EXPECT_NE(md.find("Fig. 3.8"), std::string::npos);
  EXPECT_NE(md.find("Fig. 3.10"), std::string::npos);
  EXPECT_NE(md.find("Tests not run"), std::string::npos);
  EXPECT_NE(md.find("P07 "), std::string::npos);

  // stats.json: parses, and holds the report's numbers exactly
  const nlohmann::json stats = nlohmann::json::parse(readText(out + "/stats.json"));
  ASSERT_EQ(stats["parts"].size(), report_->parts.size());
  for (std::size_t p = 0; p < report_->parts.size(); ++p) {
    const PartReport& part = report_->parts[p];
    const nlohmann::json& pj = stats["parts"][p];
    EXPECT_EQ(pj["name"], part.results.name);
    ASSERT_EQ(pj["conditions"].size(), part.conditions.size());
    for (std::size_t c = 0; c < part.conditions.size(); ++c) {
      const nlohmann::json& cj = pj["conditions"][c];
      const MeasureSummary& t = part.conditions[c].completion_time;
      EXPECT_EQ(cj["name"], part.conditions[c].name);
      EXPECT_EQ(cj["n"], t.n);
      EXPECT_EQ(cj["mean"].get<double>(), *t.mean);  // full precision: exactly the same double
      EXPECT_EQ(cj["sd"].get<double>(), *t.sd);
    }
    std::size_t run = 0;
    for (const StudyTest& t : part.tests) {
      if (!t.result) continue;
      ASSERT_LT(run, pj["tests"].size());
      const nlohmann::json& tj = pj["tests"][run++];
      EXPECT_EQ(tj["name"], t.name);
      EXPECT_EQ(tj["conditions"].get<std::vector<std::string>>(), t.conditions);
      EXPECT_EQ(tj["alternative"], toString(t.alternative));
      EXPECT_EQ(tj["statistic"].get<double>(), t.result->statistic);
      EXPECT_EQ(tj["p_value"].get<double>(), t.result->p_value);
      EXPECT_EQ(tj["method"], t.result->method);
      EXPECT_EQ(tj["effect_size"].get<double>(), t.result->effect_size);
      EXPECT_EQ(tj["effect_name"], t.result->effect_name);
      EXPECT_EQ(tj["n"], t.result->n);
    }
    EXPECT_EQ(run, pj["tests"].size());
    EXPECT_EQ(pj["tests"].size() + pj["skipped_tests"].size(), part.tests.size());
  }
  // a mean against the hand computation, through the file
  EXPECT_NEAR(stats["parts"][0]["conditions"][0]["mean"].get<double>(),
              handMean(valuesOf(expected_->full_time["tr-tr"])), 1e-12);
  EXPECT_NEAR(stats["parts"][0]["relative_times"]["summary"]["vsd"]["mean"].get<double>(),
              *report_->parts[0].relative->summary[1].mean, 0.0);
}

TEST_F(StudyReportTest, AnalyzeCommandWritesAndSummarizes) {
  const std::string out = *dir_ + "/command";
  const nlohmann::json summary = analyze({*path_, out});
  ASSERT_EQ(summary["parts"].size(), 2u);
  EXPECT_EQ(summary["parts"][0]["name"], "full-task");
  EXPECT_EQ(summary["parts"][0]["conditions"].get<std::vector<std::string>>(), kFull);
  EXPECT_EQ(summary["parts"][0]["tests"], 19);
  EXPECT_EQ(summary["parts"][1]["tests"], 0);
  EXPECT_EQ(summary["parts"][1]["skipped_tests"], 7);
  for (const auto& f : summary["files"]) {
    EXPECT_TRUE(std::filesystem::is_regular_file(f.get<std::string>())) << f;
  }
  EXPECT_THROW(analyze({*path_, ""}), InputError);
}

// ---- inputs that are not a study ----

// The message of the InputError `f` throws, or "" if it throws none.
template <typename F>
std::string inputErrorOf(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not an InputError: " << e.what();
  }
  return "";
}

TEST(StudyReportErrors, FilesThatAreNotAStudyDatabase) {
  const std::string dir = glissade::testing::testDirectory("report_errors_");

  const std::string missing = dir + "/missing.db";
  std::string message = inputErrorOf([&] { analyzeStudy(missing); });
  EXPECT_NE(message.find(missing), std::string::npos) << message;
  EXPECT_NE(message.find("expected a glissade study database"), std::string::npos) << message;
  EXPECT_FALSE(std::filesystem::exists(missing));  // read-only: nothing created

  const std::string text = dir + "/notes.txt";
  std::ofstream(text) << "participant,time\nP01,12.5\n";
  message = inputErrorOf([&] { analyzeStudy(text); });
  EXPECT_NE(message.find(text), std::string::npos) << message;
  EXPECT_NE(message.find("SQLITE_NOTADB"), std::string::npos) << message;

  const std::string empty = dir + "/empty.db";
  std::ofstream(empty).close();
  message = inputErrorOf([&] { analyzeStudy(empty); });
  EXPECT_NE(message.find("not a glissade study database"), std::string::npos) << message;

  // an SQLite file of someone else's
  const std::string other = dir + "/other.db";
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(other.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, "CREATE TABLE trials (x); PRAGMA application_id = 7", nullptr,
                         nullptr, nullptr),
            SQLITE_OK);
  sqlite3_close(db);
  message = inputErrorOf([&] { analyzeStudy(other); });
  EXPECT_NE(message.find(other), std::string::npos) << message;
  EXPECT_NE(message.find("application_id 7"), std::string::npos) << message;
}

TEST(StudyReportErrors, AStudyWithoutCompletedRecordedTrials) {
  const std::string path = glissade::testing::testDirectory("report_errors_") + "/study.db";
  {
    StudyDatabase db(path);
    db.addParticipant("P01");
    const std::int64_t s = db.startSession({"P01", "ch3-study", "", ch3ProtocolText()});
    // a completed practice trial and an aborted recorded one: nothing to analyse
    std::int64_t t = db.startTrial({s, 0, "tr-tr", "tr-tr", true, 0, 0, 0.0});
    TrialMetrics m;
    m.completion_time = 40.0;
    db.finishTrial(t, TrialState::kCompleted, 40.0, m);
    t = db.startTrial({s, 0, "tr-tr", "tr-tr", false, 0, 1, 0.0});
    db.finishTrial(t, TrialState::kAborted, 10.0, TrialMetrics{}, "gave up");
  }
  const std::string message = inputErrorOf([&] { analyzeStudy(path); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("no completed recorded trial (1 recorded trials, 1 aborted"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("expected at least one recorded (non-practice) trial"), std::string::npos)
      << message;
}

TEST(StudyReportErrors, AnOutputDirectoryThatCannotBeMade) {
  const std::string dir = glissade::testing::testDirectory("report_errors_");
  const std::string path = dir + "/study.db";
  buildStudy(path);
  const StudyReport report = analyzeStudy(path);
  const std::string file = dir + "/a-file";
  std::ofstream(file) << "x";
  const std::string message = inputErrorOf([&] { writeStudyReport(report, file + "/out"); });
  EXPECT_NE(message.find(file + "/out"), std::string::npos) << message;
}

TEST_F(StudyReportTest, StudyQueryReadsTheWholeRecordAndWritesNothing) {
  const std::string before = readText(*path_);
  {
    record::StudyQuery query(*path_);
    EXPECT_EQ(query.participants().size(), 13u);
    const std::vector<record::Session> sessions = query.sessions();
    ASSERT_EQ(sessions.size(), 14u);
    EXPECT_EQ(sessions[0].start.participant_id, "P01");
    EXPECT_EQ(query.protocolText(sessions[0].id), ch3ProtocolText());
    EXPECT_THROW(query.protocolText(999), std::invalid_argument);
    // recorded trials: 13 x 3 full-task, less P04's vsd, plus P09's repeat and P12's second
    // run, then 13 + 2 partial-task ones; no practice trial among them
    const std::vector<record::RecordedTrial> recorded = query.recordedTrials();
    EXPECT_EQ(recorded.size(), 13u * 3 - 1 + 1 + 1 + 15);
    std::map<std::string, int> states;
    for (const record::RecordedTrial& r : recorded) {
      EXPECT_FALSE(r.trial.start.practice);
      ++states[record::toString(r.trial.state)];
    }
    EXPECT_EQ(states["aborted"], 1);
    EXPECT_EQ(states["repeated"], 1);
    const std::vector<record::RecordedTrial> completed = query.completedTrials();
    EXPECT_EQ(static_cast<int>(completed.size()), states["completed"]);
    EXPECT_EQ(completed.front().participant_id, "P01");
    // answers: 5 items x 3 conditions x 13, less P04's vsd and P05's one, plus P01's part-level
    EXPECT_EQ(query.answers().size(), 5u * 3 * 13 - 5 - 1 + 1);
  }
  EXPECT_EQ(readText(*path_), before);
}

TEST(StudyReportRecord, ReadsAStudyStillOpenForWritingAndWithoutProtocolText) {
  const std::string path = glissade::testing::testDirectory("report_record_") + "/study.db";
  StudyDatabase db(path);  // stays open, as during a study
  for (const std::string p : {"P1", "P2", "P10"}) {
    db.addParticipant(p);
    const std::int64_t s = db.startSession({p, "adhoc", "", ""});
    int ordinal = 0;
    for (const std::string c : {"zeta", "alpha"}) {
      const std::int64_t t = db.startTrial({s, 0, c, c, false, 0, ordinal++, 0.0});
      TrialMetrics m;
      m.completion_time = (c == "zeta" ? 10.0 : 20.0) + p.size();
      db.finishTrial(t, TrialState::kCompleted, 1.0, m);
    }
  }
  const StudyReport report = analyzeStudy(path);
  ASSERT_EQ(report.parts.size(), 1u);
  EXPECT_EQ(report.parts[0].results.name, "part-0");
  // no protocol: conditions sorted by name, participants in natural order
  EXPECT_EQ(report.parts[0].results.conditions, (std::vector<std::string>{"alpha", "zeta"}));
  EXPECT_EQ(report.parts[0].results.participants, (std::vector<std::string>{"P1", "P2", "P10"}));
  EXPECT_EQ(report.notes.size(), 3u + 0u);  // one note per session without a protocol text
  EXPECT_NE(report.notes[0].find("no protocol text stored"), std::string::npos);
}

}  // namespace
}  // namespace glissade::analysis
