#include "analysis/report_markdown.h"

#include <cmath>
#include <cstdio>

namespace glissade::analysis {
namespace {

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

}  // namespace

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

}  // namespace glissade::analysis
