#include "analysis/study_report.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>

#include "analysis/report_figures.h"
#include "analysis/report_json.h"
#include "analysis/report_markdown.h"
#include "glissade/io/input_error.h"

namespace glissade::analysis {
namespace {

// The summary of `values`: mean, median, min and max from one value, the SD from two.
MeasureSummary summarizeMeasure(const std::vector<double>& values) {
  MeasureSummary m;
  m.n = static_cast<int>(values.size());
  if (values.size() >= 2) {
    const Summary s = summarize(values);
    m.mean = s.mean;
    m.sd = s.sd;
    m.median = s.median;
    m.min = s.min;
    m.max = s.max;
  } else if (values.size() == 1) {
    m.mean = m.median = m.min = m.max = values.front();
  }
  return m;
}

// The values of one measure of condition `c` over the part's participants who have it.
std::vector<double> column(
    const PartResults& part, int c,
    const std::function<std::optional<double>(const ConditionResult&)>& get) {
  std::vector<double> values;
  for (const auto& row : part.cells) {
    if (const std::optional<double> v = get(row[c])) values.push_back(*v);
  }
  return values;
}

// The completion time of a cell, for column().
std::optional<double> timeOf(const ConditionResult& r) { return r.completion_time; }

// The mean of the items a participant answered for a condition.
std::optional<double> likertOverall(const ConditionResult& r) {
  double sum = 0.0;
  int n = 0;
  for (const std::optional<double>& v : r.likert) {
    if (v) {
      sum += *v;
      ++n;
    }
  }
  if (n == 0) return std::nullopt;
  return sum / n;
}

// Table 3.2's and 3.3's numbers for condition `c`.
ConditionSummary summarizeCondition(const PartResults& part, int c) {
  ConditionSummary s;
  s.name = part.conditions[c];
  s.completion_time = summarizeMeasure(column(part, c, timeOf));
  s.contacts =
      summarizeMeasure(column(part, c, [](const ConditionResult& r) { return r.contacts; }));
  s.stroop_score =
      summarizeMeasure(column(part, c, [](const ConditionResult& r) { return r.stroop_score; }));
  for (std::size_t i = 0; i < part.items.size(); ++i) {
    s.likert.push_back(
        summarizeMeasure(column(part, c, [i](const ConditionResult& r) { return r.likert[i]; })));
  }
  s.likert_overall = summarizeMeasure(column(part, c, likertOverall));
  return s;
}

// Fig. 3.8's numbers: every other condition against the first.
RelativeTimes relativeTimes(const PartResults& part,
                            const std::vector<ConditionSummary>& summaries) {
  RelativeTimes rel;
  rel.reference = part.conditions.front();
  rel.participants = part.participants;
  for (std::size_t c = 1; c < part.conditions.size(); ++c) {
    rel.conditions.push_back(part.conditions[c]);
  }
  std::vector<std::vector<double>> per_condition(rel.conditions.size());
  for (const auto& row : part.cells) {
    std::vector<std::optional<double>> percents;
    const std::optional<double> ref = row[0].completion_time;
    for (std::size_t c = 1; c < part.conditions.size(); ++c) {
      std::optional<double> percent;
      // a reference time of zero leaves the ratio undefined: a missing value
      if (ref && *ref > 0.0 && row[c].completion_time) {
        percent = 100.0 * (*row[c].completion_time - *ref) / *ref;
        per_condition[c - 1].push_back(*percent);
      }
      percents.push_back(percent);
    }
    rel.percent.push_back(std::move(percents));
  }
  const MeasureSummary& ref_time = summaries.front().completion_time;
  for (std::size_t c = 0; c < rel.conditions.size(); ++c) {
    rel.summary.push_back(summarizeMeasure(per_condition[c]));
    const MeasureSummary& time = summaries[c + 1].completion_time;
    std::optional<double> of_means;
    if (ref_time.mean && *ref_time.mean > 0.0 && time.mean) {
      of_means = 100.0 * (*time.mean - *ref_time.mean) / *ref_time.mean;
    }
    rel.percent_of_means.push_back(of_means);
  }
  return rel;
}

// Runs `test` unless fewer than kMinTestParticipants take part or statistics.h refuses the data.
StudyTest runTest(StudyTest test, bool enough, const std::string& too_few,
                  const std::function<TestResult()>& run) {
  if (!enough) {
    test.skipped = too_few;
    return test;
  }
  try {
    test.result = run();
  } catch (const std::invalid_argument& e) {
    test.skipped = std::string("not computable on these data: ") + e.what();
  }
  return test;
}

// Friedman, then every pair's paired and independent tests, two-sided and `less`.
std::vector<StudyTest> partTests(const PartResults& part) {
  std::vector<StudyTest> tests;
  const int k = static_cast<int>(part.conditions.size());
  const std::string min_text = std::to_string(kMinTestParticipants);

  // Friedman across every condition, on the participants with all of them
  {
    StudyTest t;
    t.name = "Friedman";
    t.conditions = part.conditions;
    std::vector<std::vector<double>> blocks;
    for (const auto& row : part.cells) {
      std::vector<double> block;
      for (const ConditionResult& r : row) {
        if (r.completion_time) block.push_back(*r.completion_time);
      }
      if (static_cast<int>(block.size()) == k) blocks.push_back(std::move(block));
    }
    t.participants = static_cast<int>(blocks.size());
    if (k < 3) {
      t.skipped = std::to_string(k) + " condition" + (k == 1 ? "" : "s") +
                  ": Friedman needs at least 3 (the pairwise tests compare two)";
      tests.push_back(std::move(t));
    } else {
      tests.push_back(runTest(std::move(t), static_cast<int>(blocks.size()) >= kMinTestParticipants,
                              "only " + std::to_string(blocks.size()) +
                                  " participants have a completion time under all " +
                                  std::to_string(k) + " conditions; at least " + min_text +
                                  " needed",
                              [&] { return friedman(blocks); }));
    }
  }

  // every pair (a, b), a before b: paired on the participants with both, then independent
  for (int a = 0; a < k; ++a) {
    for (int b = a + 1; b < k; ++b) {
      std::vector<double> x;
      std::vector<double> y;
      for (const auto& row : part.cells) {
        if (row[a].completion_time && row[b].completion_time) {
          x.push_back(*row[a].completion_time);
          y.push_back(*row[b].completion_time);
        }
      }
      const std::vector<double> xa = column(part, a, timeOf);
      const std::vector<double> yb = column(part, b, timeOf);
      const std::string& na = part.conditions[a];
      const std::string& nb = part.conditions[b];
      const std::string paired_few = "only " + std::to_string(x.size()) +
                                     " participants have a completion time under both " + na +
                                     " and " + nb + "; at least " + min_text + " needed";
      const std::string independent_few =
          na + " has " + std::to_string(xa.size()) + " completion times and " + nb + " has " +
          std::to_string(yb.size()) + "; at least " + min_text + " each needed";
      const bool paired_enough = static_cast<int>(x.size()) >= kMinTestParticipants;
      const bool independent_enough = static_cast<int>(xa.size()) >= kMinTestParticipants &&
                                      static_cast<int>(yb.size()) >= kMinTestParticipants;
      for (const Alternative alt : {Alternative::kTwoSided, Alternative::kLess}) {
        StudyTest t;
        t.conditions = {na, nb};
        t.alternative = alt;
        t.participants = static_cast<int>(x.size());
        t.name = "sign test";
        tests.push_back(runTest(t, paired_enough, paired_few, [&] { return signTest(x, y, alt); }));
        t.name = "Wilcoxon signed-rank";
        tests.push_back(
            runTest(t, paired_enough, paired_few, [&] { return wilcoxonSignedRank(x, y, alt); }));
        t.name = "Mann-Whitney U";
        t.paired = false;
        t.participants = static_cast<int>(xa.size() + yb.size());
        tests.push_back(runTest(t, independent_enough, independent_few,
                                [&] { return mannWhitneyU(xa, yb, alt); }));
      }
    }
  }
  return tests;
}

// Writes `text` to `path`; throws InputError naming the file.
void writeFile(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) {
    throw InputError(path.string(), 0, "--out", path.parent_path().string(),
                     "a directory where the report's files can be written");
  }
}

}  // namespace

const char* toString(Alternative alternative) {
  switch (alternative) {
    case Alternative::kTwoSided: return "two-sided";
    case Alternative::kLess: return "less";
    case Alternative::kGreater: return "greater";
  }
  return "two-sided";
}

StudyReport analyzeResults(const StudyResults& results) {
  StudyReport report;
  report.db_path = results.path;
  report.protocol_name = results.protocol_name;
  report.scale_points = results.scale_points;
  report.participants = results.participants;
  report.sessions = results.sessions;
  report.notes = results.notes;
  std::set<std::string> used_files;
  for (const PartResults& part : results.parts) {
    PartReport pr;
    pr.results = part;
    for (std::size_t c = 0; c < part.conditions.size(); ++c) {
      pr.conditions.push_back(summarizeCondition(part, static_cast<int>(c)));
      pr.has_stroop = pr.has_stroop || pr.conditions.back().stroop_score.n > 0;
    }
    if (part.conditions.size() >= 2) {
      pr.relative = relativeTimes(part, pr.conditions);
    } else {
      report.notes.push_back("part " + part.name + ": " + std::to_string(part.conditions.size()) +
                             " condition(s): nothing to compare, no relative times and no tests");
    }
    if (part.conditions.size() >= 2) pr.tests = partTests(part);
    pr.figures = partFigures(pr, &used_files);
    report.parts.push_back(std::move(pr));
  }
  return report;
}

StudyReport analyzeStudy(const std::string& db_path) {
  return analyzeResults(loadStudyResults(db_path));
}

std::vector<std::string> reportFiles(const StudyReport& report) {
  std::vector<std::string> files = {"report.md", "stats.json"};
  for (const PartReport& part : report.parts) {
    for (const Figure& f : part.figures) files.push_back(f.file);
  }
  return files;
}

void writeStudyReport(const StudyReport& report, const std::string& out_dir) {
  const std::filesystem::path dir(out_dir);
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error || !std::filesystem::is_directory(dir)) {
    throw InputError(out_dir, 0, "--out", out_dir,
                     "a directory that can be created and written (" +
                         (error ? error.message() : std::string("not a directory")) + ")");
  }
  writeFile(dir / "report.md", reportMarkdown(report));
  writeFile(dir / "stats.json", reportJson(report));
  for (const PartReport& part : report.parts) {
    for (const Figure& f : part.figures) writeFile(dir / f.file, f.svg);
  }
}

}  // namespace glissade::analysis
