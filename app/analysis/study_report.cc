#include "analysis/study_report.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "analysis/svg_chart.h"
#include "glissade/io/input_error.h"

namespace glissade::analysis {
namespace {

using Json = nlohmann::ordered_json;

// The rule by which trials become values, as the report states it.
constexpr const char* kCountingRule =
    "Only recorded trials (not practice) in state `completed` count. A repeated trial is "
    "replaced by its repetition (the repeated run is left out). An aborted or interrupted trial "
    "is a missing value, not a time: a participant without a completed trial of a condition "
    "has no value for it and drops out of the paired tests of that condition. Several completed "
    "trials of one condition (repetitions) count as their mean.";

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

// A name made safe for a file name: letters, digits, '_', '-' and '.' kept, the rest '-'.
std::string fileSlug(const std::string& name) {
  std::string slug;
  for (const char c : name) {
    const bool ok = std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-' ||
                    c == '.';
    slug += ok ? c : '-';
  }
  return slug.empty() ? std::string("unnamed") : slug;
}

// Adds a figure, its file name made unique within the report.
void addFigure(std::vector<Figure>* figures, std::set<std::string>* used, FigureKind kind,
               std::vector<std::string> conditions, const std::string& stem, std::string caption,
               const BarChart& chart) {
  std::string file = "fig-" + stem + ".svg";
  for (int i = 2; !used->insert(file).second; ++i) {
    file = "fig-" + stem + "-" + std::to_string(i) + ".svg";
  }
  figures->push_back({kind, std::move(conditions), file, std::move(caption), renderSvg(chart)});
}

// The part's figures, their file names unique among `used`.
std::vector<Figure> partFigures(const PartReport& report, std::set<std::string>* used) {
  std::vector<Figure> figures;
  const PartResults& part = report.results;
  const std::string slug = fileSlug(part.name);
  const int k = static_cast<int>(part.conditions.size());
  const std::string mean_label = "mean \xC2\xB1 SD";

  // Table 3.2 as bars: the mean time per condition with its SD
  {
    BarChart chart;
    chart.title = part.name + ": completion time per condition (Table 3.2)";
    chart.y_label = "completion time [s]";
    chart.series = {mean_label};
    for (const ConditionSummary& c : report.conditions) {
      chart.groups.push_back({c.name + " (n=" + std::to_string(c.completion_time.n) + ")",
                              {c.completion_time.mean}, {c.completion_time.sd}});
    }
    addFigure(&figures, used, FigureKind::kTimes, {}, slug + "-times",
              part.name + ": mean completion time per condition, error bars one SD", chart);
  }

  // Fig. 3.8: each participant's time relative to the reference, their mean last
  if (report.relative) {
    const RelativeTimes& rel = *report.relative;
    BarChart chart;
    chart.title = part.name + ": time relative to " + rel.reference + " (Fig. 3.8)";
    chart.y_label = "(t - t_" + rel.reference + ") / t_" + rel.reference + " [%]";
    chart.series = rel.conditions;
    for (std::size_t p = 0; p < rel.participants.size(); ++p) {
      bool any = false;
      for (const auto& v : rel.percent[p]) any = any || v.has_value();
      if (any) chart.groups.push_back({rel.participants[p], rel.percent[p], {}});
    }
    BarGroup mean{mean_label, {}, {}};
    for (const MeasureSummary& s : rel.summary) {
      mean.values.push_back(s.mean);
      mean.errors.push_back(s.sd);
    }
    chart.groups.push_back(std::move(mean));
    chart.lines.push_back({0.0, rel.reference + " (reference)"});
    addFigure(&figures, used, FigureKind::kRelative, rel.conditions, slug + "-relative",
              part.name + ": each participant's completion time relative to " + rel.reference +
                  ", 100 (t - t_ref) / t_ref, and the mean with one SD",
              chart);
  }

  // Fig. 3.10: every pair of conditions side by side, per participant, the means last
  for (int a = 0; a < k; ++a) {
    for (int b = a + 1; b < k; ++b) {
      BarChart chart;
      chart.title = part.name + ": " + part.conditions[a] + " and " + part.conditions[b] +
                    " (Fig. 3.10)";
      chart.y_label = "completion time [s]";
      chart.series = {part.conditions[a], part.conditions[b]};
      for (std::size_t p = 0; p < part.participants.size(); ++p) {
        const auto& row = part.cells[p];
        if (row[a].completion_time || row[b].completion_time) {
          chart.groups.push_back(
              {part.participants[p], {row[a].completion_time, row[b].completion_time}, {}});
        }
      }
      const MeasureSummary& ta = report.conditions[a].completion_time;
      const MeasureSummary& tb = report.conditions[b].completion_time;
      chart.groups.push_back({mean_label, {ta.mean, tb.mean}, {ta.sd, tb.sd}});
      addFigure(&figures, used, FigureKind::kPair, chart.series,
                slug + "-" + fileSlug(part.conditions[a]) + "-vs-" + fileSlug(part.conditions[b]),
                part.name + ": each participant's completion time under " + part.conditions[a] +
                    " and " + part.conditions[b] + " side by side, and the means with one SD",
                chart);
    }
  }

  // Table 3.3 as bars: the mean score per item and condition
  if (!part.items.empty()) {
    BarChart chart;
    chart.title = part.name + ": mean questionnaire score (Table 3.3)";
    chart.y_label = "score [points]";
    chart.series = part.conditions;
    for (std::size_t i = 0; i <= part.items.size(); ++i) {
      BarGroup group;
      group.label = i < part.items.size() ? part.items[i] : std::string("overall");
      for (const ConditionSummary& c : report.conditions) {
        const MeasureSummary& m = i < part.items.size() ? c.likert[i] : c.likert_overall;
        group.values.push_back(m.mean);
        group.errors.push_back(m.sd);
      }
      chart.groups.push_back(std::move(group));
    }
    addFigure(&figures, used, FigureKind::kLikert, part.conditions, slug + "-likert",
              part.name + ": mean Likert score per item and condition, error bars one SD", chart);
  }
  return figures;
}

// ---- Markdown ----

// A number with `decimals` decimals, or "n/a".
std::string fixed(const std::optional<double>& v, int decimals) {
  if (!v) return "n/a";
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, *v);
  return text;
}

// A p-value: four decimals, or three significant digits in scientific notation below 0.001.
std::string pText(double p) {
  char text[64];
  std::snprintf(text, sizeof text, p >= 1e-3 ? "%.4f" : "%.3e", p);
  return text;
}

// A statistic or effect size: six significant digits.
std::string general(double v) {
  char text[64];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

// Text in a Markdown table cell: the pipe escaped, line breaks flattened.
std::string cell(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '|') {
      out += "\\|";
    } else if (c == '\n' || c == '\r') {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out;
}

// One row of a Markdown table.
std::string row(const std::vector<std::string>& cells) {
  std::string line = "|";
  for (const std::string& c : cells) line += " " + c + " |";
  return line + "\n";
}

// The line under a Markdown table's head.
std::string rule(std::size_t columns) {
  std::string line = "|";
  for (std::size_t i = 0; i < columns; ++i) line += " --- |";
  return line + "\n";
}

// A figure embedded by its file name, the caption as alt text.
std::string figureLine(const Figure& f) {
  return "![" + cell(f.caption) + "](" + f.file + ")\n\n";
}

// "a vs b vs c".
std::string conditionsText(const std::vector<std::string>& conditions) {
  std::string text;
  for (const std::string& c : conditions) text += (text.empty() ? "" : " vs ") + c;
  return text;
}

// One part's section of report.md.
std::string partMarkdown(const PartReport& report, int scale_points) {
  const PartResults& part = report.results;
  std::string md = "## Part " + cell(part.name) + "\n\n";

  // what went into the values
  int completed = 0;
  int timed = 0;
  int unfinished = 0;
  int repeated = 0;
  for (const auto& r : part.cells) {
    for (const ConditionResult& c : r) {
      completed += c.completed_trials;
      timed += c.timed_trials;
      unfinished += c.unfinished_trials;
      repeated += c.repeated_trials;
    }
  }
  md += std::to_string(part.participants.size()) + " participants, " +
        std::to_string(part.conditions.size()) + " conditions (" +
        cell(conditionsText(part.conditions)) + "). Recorded trials: " +
        std::to_string(completed) + " completed (" + std::to_string(timed) +
        " with a completion time), " + std::to_string(repeated) +
        " repeated (replaced by their repetition), " + std::to_string(unfinished) +
        " aborted or interrupted (missing values).\n\n";

  // Table 3.2
  md += "### Completion time per condition (Table 3.2)\n\n";
  std::vector<std::string> head = {"Condition", "n", "Mean [s]", "SD [s]", "Median [s]",
                                   "Min [s]", "Max [s]", "Contacts per trial (mean)",
                                   "Contacts SD"};
  if (report.has_stroop) {
    head.insert(head.end(), {"Stroop n", "Stroop score (mean)", "Stroop SD"});
  }
  md += row(head) + rule(head.size());
  for (const ConditionSummary& c : report.conditions) {
    const MeasureSummary& t = c.completion_time;
    std::vector<std::string> cells = {cell(c.name), std::to_string(t.n), fixed(t.mean, 2),
                                      fixed(t.sd, 2), fixed(t.median, 2), fixed(t.min, 2),
                                      fixed(t.max, 2), fixed(c.contacts.mean, 2),
                                      fixed(c.contacts.sd, 2)};
    if (report.has_stroop) {
      cells.insert(cells.end(), {std::to_string(c.stroop_score.n), fixed(c.stroop_score.mean, 2),
                                 fixed(c.stroop_score.sd, 2)});
    }
    md += row(cells);
  }
  md += "\n";
  for (const Figure& f : report.figures) {
    if (f.kind == FigureKind::kTimes) {
      md += figureLine(f);
    }
  }

  // each participant's values
  md += "### Per participant: completion time [s]\n\n";
  head = {"Participant"};
  for (const std::string& c : part.conditions) head.push_back(cell(c));
  head.push_back("Trials left out");
  md += row(head) + rule(head.size());
  for (std::size_t p = 0; p < part.participants.size(); ++p) {
    std::vector<std::string> cells = {cell(part.participants[p])};
    std::string left_out;
    for (std::size_t c = 0; c < part.conditions.size(); ++c) {
      const ConditionResult& r = part.cells[p][c];
      std::string value = fixed(r.completion_time, 2);
      if (r.timed_trials > 1) value += " (mean of " + std::to_string(r.timed_trials) + ")";
      cells.push_back(value);
      if (r.unfinished_trials > 0) {
        left_out += (left_out.empty() ? "" : "; ") + part.conditions[c] + ": " +
                    std::to_string(r.unfinished_trials) + " aborted/interrupted";
      }
      if (r.repeated_trials > 0) {
        left_out += (left_out.empty() ? "" : "; ") + part.conditions[c] + ": " +
                    std::to_string(r.repeated_trials) + " repeated";
      }
    }
    cells.push_back(left_out.empty() ? std::string("none") : cell(left_out));
    md += row(cells);
  }
  md += "\n";

  // Table 3.3
  if (!part.items.empty()) {
    md += "### Questionnaire: mean score per condition (Table 3.3)\n\n";
    md += "Scores from 1 to " + std::to_string(scale_points) +
          ", higher meaning more agreement. Overall: the mean over the participants of each "
          "participant's mean over the items they answered.\n\n";
    head = {"Condition"};
    for (const std::string& item : part.items) head.push_back(cell(item));
    head.insert(head.end(), {"Overall", "Overall SD", "n"});
    md += row(head) + rule(head.size());
    for (const ConditionSummary& c : report.conditions) {
      std::vector<std::string> cells = {cell(c.name)};
      for (const MeasureSummary& m : c.likert) cells.push_back(fixed(m.mean, 2));
      cells.push_back(c.likert_overall.mean ? fixed(c.likert_overall.mean, 2) + "/" +
                                                  std::to_string(scale_points)
                                            : std::string("n/a"));
      cells.push_back(fixed(c.likert_overall.sd, 2));
      cells.push_back(std::to_string(c.likert_overall.n));
      md += row(cells);
    }
    md += "\n";
    for (const Figure& f : report.figures) {
      if (f.kind == FigureKind::kLikert) {
        md += figureLine(f);
      }
    }
  }

  // Fig. 3.8
  if (report.relative) {
    const RelativeTimes& rel = *report.relative;
    md += "### Time relative to " + cell(rel.reference) + " (Fig. 3.8)\n\n";
    md += "Reference: the part's first condition, " + cell(rel.reference) +
          ". Per participant with both times, 100 (t - t_ref) / t_ref [%]: negative is faster "
          "than the reference.\n\n";
    head = {"Participant"};
    for (const std::string& c : rel.conditions) head.push_back(cell(c) + " [%]");
    md += row(head) + rule(head.size());
    for (std::size_t p = 0; p < rel.participants.size(); ++p) {
      std::vector<std::string> cells = {cell(rel.participants[p])};
      for (const auto& v : rel.percent[p]) cells.push_back(fixed(v, 1));
      md += row(cells);
    }
    std::vector<std::string> n_row = {"n"};
    std::vector<std::string> mean_row = {"mean of the percentages"};
    std::vector<std::string> sd_row = {"SD of the percentages"};
    std::vector<std::string> of_means_row = {"difference of the means"};
    for (std::size_t c = 0; c < rel.conditions.size(); ++c) {
      n_row.push_back(std::to_string(rel.summary[c].n));
      mean_row.push_back(fixed(rel.summary[c].mean, 1));
      sd_row.push_back(fixed(rel.summary[c].sd, 1));
      of_means_row.push_back(fixed(rel.percent_of_means[c], 1));
    }
    md += row(n_row) + row(mean_row) + row(sd_row) + row(of_means_row) + "\n";
    for (const Figure& f : report.figures) {
      if (f.kind == FigureKind::kRelative) {
        md += figureLine(f);
      }
    }
  }

  // Fig. 3.10
  bool pair_heading = false;
  for (const Figure& f : report.figures) {
    if (f.kind != FigureKind::kPair) continue;
    if (!pair_heading) {
      md += "### Two conditions side by side (Fig. 3.10)\n\n";
      md += "One figure per pair of conditions: each participant's two completion times, and "
            "the means of all times with one SD.\n\n";
      pair_heading = true;
    }
    md += figureLine(f);
  }

  // the tests
  md += "### Tests on the completion time\n\n";
  md += "Paired tests on the participants with both conditions; Mann-Whitney on all times of "
        "each condition as independent samples (as chapter 1). Alternative `less`: the first "
        "condition is faster. Effect sizes: Kendall's W (Friedman), Cohen's g = k/n - 0.5 "
        "(sign), rank-biserial correlations (Wilcoxon, Mann-Whitney), positive when the first "
        "condition's times are larger. Statistic: Friedman's chi-square, the sign test's number "
        "of positive differences, Wilcoxon's min(W+, W-) two-sided and W+ one-sided, the first "
        "condition's U. Participants: those with every condition tested (paired) or n1 + n2 "
        "(Mann-Whitney); n: what the test used (blocks, non-zero differences, n1 + n2).\n\n";
  std::string table;
  std::string skipped;
  for (const StudyTest& t : report.tests) {
    if (!t.result) {
      skipped += "- " + t.name + ", " + cell(conditionsText(t.conditions)) + ", " +
                 toString(t.alternative) + ": skipped, " + t.skipped + ".\n";
      continue;
    }
    const TestResult& r = *t.result;
    table += row({t.name, cell(conditionsText(t.conditions)), toString(t.alternative),
                  std::to_string(t.participants), std::to_string(r.n), general(r.statistic),
                  pText(r.p_value), r.method, general(r.effect_size) + " (" + r.effect_name + ")"});
  }
  if (table.empty()) {
    md += "No test could be run on this part.\n\n";
  } else {
    head = {"Test", "Conditions", "Alternative", "Participants", "n", "Statistic", "p",
            "Method", "Effect size"};
    md += row(head) + rule(head.size()) + table + "\n";
  }
  if (!skipped.empty()) md += "Tests not run:\n\n" + skipped + "\n";
  return md;
}

// ---- JSON ----

// A figure's kind as stats.json names it.
const char* figureKindName(FigureKind kind) {
  switch (kind) {
    case FigureKind::kTimes: return "times";
    case FigureKind::kRelative: return "relative";
    case FigureKind::kPair: return "pair";
    case FigureKind::kLikert: return "likert";
  }
  return "times";
}

// A number, or null for a missing value.
Json optionalNumber(const std::optional<double>& v) { return v ? Json(*v) : Json(nullptr); }

// A summary as an object; its missing numbers null.
Json measureJson(const MeasureSummary& m) {
  return Json{{"n", m.n},
              {"mean", optionalNumber(m.mean)},
              {"sd", optionalNumber(m.sd)},
              {"median", optionalNumber(m.median)},
              {"min", optionalNumber(m.min)},
              {"max", optionalNumber(m.max)}};
}

// One part of stats.json.
Json partJson(const PartReport& report) {
  const PartResults& part = report.results;
  Json j;
  j["name"] = part.name;
  j["reference"] = part.conditions.empty() ? Json(nullptr) : Json(part.conditions.front());
  j["conditions"] = Json::array();
  for (const ConditionSummary& c : report.conditions) {
    const MeasureSummary& t = c.completion_time;
    Json cj{{"name", c.name}, {"n", t.n}, {"mean", optionalNumber(t.mean)},
            {"sd", optionalNumber(t.sd)}, {"median", optionalNumber(t.median)},
            {"min", optionalNumber(t.min)}, {"max", optionalNumber(t.max)}};
    cj["contacts"] = measureJson(c.contacts);
    cj["stroop_score"] = measureJson(c.stroop_score);
    if (!part.items.empty()) {
      Json items = Json::object();
      for (std::size_t i = 0; i < part.items.size(); ++i) {
        items[part.items[i]] = measureJson(c.likert[i]);
      }
      cj["likert"] = Json{{"items", items}, {"overall", measureJson(c.likert_overall)}};
    }
    j["conditions"].push_back(std::move(cj));
  }
  j["items"] = part.items;

  // each participant's values, keyed by condition
  j["participants"] = Json::array();
  for (std::size_t p = 0; p < part.participants.size(); ++p) {
    Json pj{{"id", part.participants[p]}};
    Json values = Json::object();
    for (std::size_t c = 0; c < part.conditions.size(); ++c) {
      const ConditionResult& r = part.cells[p][c];
      Json v{{"completion_time", optionalNumber(r.completion_time)},
             {"contacts", optionalNumber(r.contacts)},
             {"stroop_score", optionalNumber(r.stroop_score)},
             {"completed_trials", r.completed_trials},
             {"timed_trials", r.timed_trials},
             {"unfinished_trials", r.unfinished_trials},
             {"repeated_trials", r.repeated_trials}};
      if (!part.items.empty()) {
        Json likert = Json::object();
        for (std::size_t i = 0; i < part.items.size(); ++i) {
          likert[part.items[i]] = optionalNumber(r.likert[i]);
        }
        v["likert"] = likert;
      }
      values[part.conditions[c]] = std::move(v);
    }
    pj["conditions"] = std::move(values);
    j["participants"].push_back(std::move(pj));
  }

  // Fig. 3.8's numbers
  if (report.relative) {
    const RelativeTimes& rel = *report.relative;
    Json rj{{"reference", rel.reference}, {"conditions", rel.conditions}};
    rj["percent"] = Json::array();
    for (std::size_t p = 0; p < rel.participants.size(); ++p) {
      Json values = Json::object();
      for (std::size_t c = 0; c < rel.conditions.size(); ++c) {
        values[rel.conditions[c]] = optionalNumber(rel.percent[p][c]);
      }
      rj["percent"].push_back(Json{{"id", rel.participants[p]}, {"values", values}});
    }
    rj["summary"] = Json::object();
    for (std::size_t c = 0; c < rel.conditions.size(); ++c) {
      Json s = measureJson(rel.summary[c]);
      s["percent_of_means"] = optionalNumber(rel.percent_of_means[c]);
      rj["summary"][rel.conditions[c]] = std::move(s);
    }
    j["relative_times"] = std::move(rj);
  }

  j["tests"] = Json::array();
  j["skipped_tests"] = Json::array();
  for (const StudyTest& t : report.tests) {
    if (t.result) {
      const TestResult& r = *t.result;
      j["tests"].push_back(Json{{"name", t.name},
                                {"measure", "completion_time"},
                                {"conditions", t.conditions},
                                {"alternative", toString(t.alternative)},
                                {"paired", t.paired},
                                {"statistic", r.statistic},
                                {"p_value", r.p_value},
                                {"method", r.method},
                                {"effect_size", r.effect_size},
                                {"effect_name", r.effect_name},
                                {"n", r.n},
                                {"participants", t.participants}});
    } else {
      j["skipped_tests"].push_back(Json{{"name", t.name},
                                        {"measure", "completion_time"},
                                        {"conditions", t.conditions},
                                        {"alternative", toString(t.alternative)},
                                        {"paired", t.paired},
                                        {"participants", t.participants},
                                        {"reason", t.skipped}});
    }
  }
  j["figures"] = Json::array();
  for (const Figure& f : report.figures) {
    j["figures"].push_back(Json{{"file", f.file}, {"kind", figureKindName(f.kind)},
                                {"conditions", f.conditions}, {"caption", f.caption}});
  }
  return j;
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

std::string reportMarkdown(const StudyReport& report) {
  std::string md = "# Study report" +
                   (report.protocol_name.empty() ? std::string() : ": " + report.protocol_name) +
                   "\n\n";
  md += "Database: `" + report.db_path + "`, " + std::to_string(report.participants) +
        " participants, " + std::to_string(report.sessions) + " sessions. Numbers at full "
        "precision in `stats.json`.\n\n";
  md += "**Which trials count.** " + std::string(kCountingRule) + "\n\n";
  if (!report.notes.empty()) {
    md += "**Notes.**\n\n";
    for (const std::string& note : report.notes) md += "- " + note + "\n";
    md += "\n";
  }
  for (const PartReport& part : report.parts) md += partMarkdown(part, report.scale_points);
  return md;
}

std::string reportJson(const StudyReport& report) {
  Json j;
  j["database"] = report.db_path;
  j["protocol"] = report.protocol_name;
  j["participants"] = report.participants;
  j["sessions"] = report.sessions;
  j["scale_points"] = report.scale_points;
  j["counting_rule"] = kCountingRule;
  j["notes"] = report.notes;
  j["parts"] = Json::array();
  for (const PartReport& part : report.parts) j["parts"].push_back(partJson(part));
  // dump() writes doubles with 17 significant digits: they read back as themselves
  return j.dump(2) + "\n";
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
