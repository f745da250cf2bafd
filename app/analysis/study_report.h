// The report of a user study, from its database: for every part the equivalents of the
// thesis's tables and figures (section 3.3: Table 3.2 mean and SD of the completion time per
// condition, Table 3.3 mean Likert score per condition, Fig. 3.8 each participant's time
// relative to a reference condition, Fig. 3.10 two conditions side by side; section 1.6: the
// Mann-Whitney tests of full and divided attention) and the tests of the differences.
//
// What is computed, per part, on the participants' values of study_results.h:
// - per condition: n, mean, SD (n - 1), median, min and max of the completion time [s], of the
//   contacts per trial and of the Stroop score where the task ran; the mean Likert score per
//   item and overall (the overall score of a participant is the mean of the items they
//   answered for the condition; the condition's is the mean of those over the participants);
// - the time relative to the reference condition, the part's first condition in the protocol:
//   100 (t_c - t_ref) / t_ref [%] per participant with both times (negative: faster than the
//   reference), and its mean over them;
// - on the completion time: Friedman across all conditions when there are at least 3 (the
//   participants with a time under every condition); for every pair of conditions (a, b), a
//   before b in the protocol, the paired sign test and Wilcoxon signed-rank test on the
//   participants with both times, and the Mann-Whitney U test on all times of a against all
//   times of b as independent samples (as chapter 1 did), each two-sided and one-sided with
//   alternative "less" (a faster than b). Effect sizes are those of statistics.h. A test with
//   fewer than kMinTestParticipants participants (per sample for Mann-Whitney), or one
//   statistics.h refuses (every difference zero, all ties), is listed as skipped with the reason.
// Figures (SVG, svg_chart.h; report_figures.h): per part the mean time per condition with SD error bars
// (Table 3.2), the relative times (Fig. 3.8, one bar per participant and other condition, their
// mean last, the reference as a dashed line at 0 %), one figure per pair of conditions with
// each participant's two times side by side and their means with SD error bars (Fig. 3.10;
// parts with more than two conditions get one figure per pair), and the mean Likert score per
// item and condition when the part has answers (Table 3.3).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "analysis/statistics.h"
#include "analysis/study_results.h"

namespace glissade::analysis {

// The fewest participants a test is run on: paired tests and Friedman count the participants
// with every condition tested, Mann-Whitney each condition's sample.
inline constexpr int kMinTestParticipants = 3;

// The descriptive statistics of one measure; the optionals are empty when n is too small
// (the mean and median need one value, the SD two).
struct MeasureSummary {
  int n = 0;
  std::optional<double> mean;
  std::optional<double> sd;      // sample standard deviation (n - 1)
  std::optional<double> median;
  std::optional<double> min;
  std::optional<double> max;
};

// One condition of a part, summarized over its participants.
struct ConditionSummary {
  std::string name;
  MeasureSummary completion_time;      // [s]
  MeasureSummary contacts;             // contact onsets per trial
  MeasureSummary stroop_score;         // mistakes (n = 0 where the task did not run)
  std::vector<MeasureSummary> likert;  // per item of PartResults::items [points]
  MeasureSummary likert_overall;       // per-participant means of the items [points]
};

// The Fig. 3.8 equivalent: each participant's time relative to the reference condition.
struct RelativeTimes {
  std::string reference;                 // the part's first condition
  std::vector<std::string> conditions;   // the others, in the protocol's order
  std::vector<std::string> participants; // those of the part
  // [participant][other condition]: 100 (t_c - t_ref) / t_ref [%]; empty without both times
  std::vector<std::vector<std::optional<double>>> percent;
  std::vector<MeasureSummary> summary;   // of the percentages, per other condition [%]
  // 100 (mean t_c - mean t_ref) / mean t_ref over the condition's and the reference's own
  // participants [%] (the thesis's "mean difference" of chapter 1)
  std::vector<std::optional<double>> percent_of_means;
};

// One hypothesis test on the completion time, or why it was not run.
struct StudyTest {
  std::string name;                     // "Friedman", "sign test", "Wilcoxon signed-rank",
                                        // "Mann-Whitney U" (TestResult::test)
  std::vector<std::string> conditions;  // all of the part's for Friedman, else the pair (a, b)
  Alternative alternative = Alternative::kTwoSided;
  bool paired = true;                   // false for Mann-Whitney (independent samples)
  int participants = 0;                 // with every condition tested (paired), or n1 + n2
  std::optional<TestResult> result;     // empty when skipped
  std::string skipped;                  // why it was not run; empty when it was
};

// What a figure shows.
enum class FigureKind {
  kTimes,     // mean time per condition with SD (Table 3.2)
  kRelative,  // times relative to the reference (Fig. 3.8)
  kPair,      // two conditions side by side (Fig. 3.10)
  kLikert,    // mean score per item and condition (Table 3.3)
};

// A figure of the report.
struct Figure {
  FigureKind kind = FigureKind::kTimes;
  std::vector<std::string> conditions;  // the pair of a kPair figure
  std::string file;     // name in the output directory, "fig-....svg"
  std::string caption;  // one sentence, also the Markdown alt text
  std::string svg;      // the document
};

// The report of one part.
struct PartReport {
  PartResults results;
  std::vector<ConditionSummary> conditions;  // in the order of results.conditions
  bool has_stroop = false;                   // some trial of the part has a Stroop score
  std::optional<RelativeTimes> relative;     // when the part has two conditions or more
  std::vector<StudyTest> tests;
  std::vector<Figure> figures;
};

// The report of a study.
struct StudyReport {
  std::string db_path;
  std::string protocol_name;
  int scale_points = 7;  // of the Likert scale
  int participants = 0;  // in the database
  int sessions = 0;
  std::vector<std::string> notes;  // from StudyResults, and the report's own
  std::vector<PartReport> parts;
};

// The rule by which trials become values, as the report states it.
inline constexpr const char* kCountingRule =
    "Only recorded trials (not practice) in state `completed` count. A repeated trial is "
    "replaced by its repetition (the repeated run is left out). An aborted or interrupted trial "
    "is a missing value, not a time: a participant without a completed trial of a condition "
    "has no value for it and drops out of the paired tests of that condition. Several completed "
    "trials of one condition (repetitions) count as their mean.";

// Name of an alternative as scipy spells it: "two-sided", "less", "greater".
const char* toString(Alternative alternative);

// Reads the database at `db_path` and computes the report (nothing is written). Throws
// InputError naming the file when it is not a study database or holds no completed recorded
// trial (loadStudyResults).
StudyReport analyzeStudy(const std::string& db_path);

// Computes the report of results already read.
StudyReport analyzeResults(const StudyResults& results);

// The files writeStudyReport writes, relative to its directory: report.md, stats.json and the
// figures.
std::vector<std::string> reportFiles(const StudyReport& report);

// Writes DIR/report.md (report_markdown.h), DIR/stats.json (report_json.h) and DIR/fig-*.svg, creating `out_dir` if needed; files
// of an earlier report there are overwritten. Throws InputError naming the directory or file
// when it cannot be created or written.
void writeStudyReport(const StudyReport& report, const std::string& out_dir);

}  // namespace glissade::analysis
