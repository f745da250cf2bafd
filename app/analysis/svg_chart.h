// A grouped bar chart written as a standalone SVG file: the figures of a study report (each
// participant's time under two conditions, their time relative to a reference, the means with
// their standard deviations). Plain text out, well-formed XML, every label escaped; no fonts or
// scripts beyond what a browser or a Markdown viewer draws.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace glissade::analysis {

// One group of bars, drawn side by side above one label on the x axis.
struct BarGroup {
  std::string label;
  std::vector<std::optional<double>> values;  // one per series; an empty one draws no bar
  std::vector<std::optional<double>> errors;  // half-lengths of the error bars, one per series
                                              // (or empty: none); in the values' unit
};

// A horizontal line across the plot, e.g. the reference condition at 0 %.
struct ReferenceLine {
  double value = 0.0;
  std::string label;
};

// A grouped bar chart: series[s] is drawn in every group with its own colour and named in the
// legend. Bars start at 0, so negative values hang below the axis.
struct BarChart {
  std::string title;
  std::string y_label;                // the axis title, with its unit, e.g. "time [s]"
  std::vector<std::string> series;
  std::vector<BarGroup> groups;
  std::vector<ReferenceLine> lines;   // dashed
  double width = 0.0;                 // [px]; 0 picks one from the number of bars
  double height = 360.0;              // [px]
};

// The ticks of a value axis: from `lo` to `hi` by `step`, all multiples of step.
struct AxisTicks {
  double lo = 0.0;
  double hi = 1.0;
  double step = 0.2;
};

// Ticks with a "nice" step (1, 2 or 5 times a power of ten) that cover [min_value, max_value]
// in about `target` steps; an empty or degenerate range gives [0, 1].
AxisTicks niceTicks(double min_value, double max_value, int target = 5);

// Returns `text` with &, <, >, " and ' replaced by entities and the characters XML 1.0 forbids
// (controls other than tab, newline and carriage return) dropped.
std::string escapeXml(std::string_view text);

// The chart as an SVG document. Throws std::invalid_argument if a group's values or errors do
// not match the series in number, or a value is not finite.
std::string renderSvg(const BarChart& chart);

}  // namespace glissade::analysis
