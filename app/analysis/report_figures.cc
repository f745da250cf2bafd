#include "analysis/report_figures.h"

#include <cctype>

#include "analysis/svg_chart.h"

namespace glissade::analysis {
namespace {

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

}  // namespace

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

}  // namespace glissade::analysis
