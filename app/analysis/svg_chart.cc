#include "analysis/svg_chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace glissade::analysis {
namespace {

// Colours of the series, told apart also in grey and by most colour-blind readers (Tableau 10).
const char* const kPalette[] = {"#4e79a7", "#f28e2b", "#59a14f", "#e15759", "#76b7b2",
                                "#edc948", "#b07aa1", "#ff9da7", "#9c755f", "#bab0ac"};
constexpr int kPaletteSize = sizeof kPalette / sizeof kPalette[0];

// Space around the plot [px].
constexpr double kLeft = 72.0;
constexpr double kRight = 24.0;
constexpr double kTop = 56.0;
constexpr double kBottomFlat = 36.0;     // x labels written level
constexpr double kBottomTurned = 84.0;   // x labels turned by 40 degrees
constexpr double kCharWidth = 6.2;       // a rough width of one character at 11 px [px]

// A coordinate in the file [px]: two decimals are below what any screen shows.
std::string px(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", v);
  return text;
}

// A tick label with as many decimals as the step needs, and no "-0".
std::string tickLabel(double v, double step) {
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  if (std::fabs(v) < step * 1e-6) v = 0.0;
  char text[48];
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  return text;
}

void requireFinite(double v, const std::string& what) {
  if (!std::isfinite(v)) {
    throw std::invalid_argument("renderSvg: " + what + " is " + std::to_string(v) +
                                ", expected a finite number");
  }
}

}  // namespace

AxisTicks niceTicks(double min_value, double max_value, int target) {
  if (!std::isfinite(min_value) || !std::isfinite(max_value) || min_value > max_value) {
    return {0.0, 1.0, 0.2};
  }
  if (max_value == min_value) {
    // a flat range: open it around the value
    const double pad = min_value == 0.0 ? 1.0 : std::fabs(min_value) * 0.1;
    min_value -= min_value == 0.0 ? 0.0 : pad;
    max_value += pad;
  }
  const double raw = (max_value - min_value) / std::max(1, target);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double normalized = raw / magnitude;
  const double factor = normalized <= 1.0   ? 1.0
                        : normalized <= 2.0 ? 2.0
                        : normalized <= 5.0 ? 5.0
                                            : 10.0;
  AxisTicks ticks;
  ticks.step = factor * magnitude;
  // a small tolerance, so that a value a rounding error past a tick does not add a step
  ticks.lo = std::floor(min_value / ticks.step + 1e-9) * ticks.step;
  ticks.hi = std::ceil(max_value / ticks.step - 1e-9) * ticks.step;
  return ticks;
}

std::string escapeXml(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        // XML 1.0 allows no control character but tab, newline and carriage return
        if (u >= 0x20 || c == '\t' || c == '\n' || c == '\r') out += c;
        break;
    }
  }
  return out;
}

std::string renderSvg(const BarChart& chart) {
  const int series = static_cast<int>(chart.series.size());
  const int groups = static_cast<int>(chart.groups.size());

  // check the data and find the range the axis must cover (bars start at zero)
  double lo = 0.0;
  double hi = 0.0;
  std::size_t longest_label = 0;
  for (int g = 0; g < groups; ++g) {
    const BarGroup& group = chart.groups[g];
    if (static_cast<int>(group.values.size()) != series ||
        (!group.errors.empty() && static_cast<int>(group.errors.size()) != series)) {
      throw std::invalid_argument("renderSvg: group " + std::to_string(g) + " (" + group.label +
                                  ") has " + std::to_string(group.values.size()) + " values and " +
                                  std::to_string(group.errors.size()) + " errors, expected " +
                                  std::to_string(series) + " (one per series) and 0 or " +
                                  std::to_string(series) + " errors");
    }
    longest_label = std::max(longest_label, group.label.size());
    for (int s = 0; s < series; ++s) {
      if (!group.values[s]) continue;
      const double v = *group.values[s];
      requireFinite(v, "group " + std::to_string(g) + " value " + std::to_string(s));
      double e = 0.0;
      if (!group.errors.empty() && group.errors[s]) {
        e = std::fabs(*group.errors[s]);
        requireFinite(e, "group " + std::to_string(g) + " error " + std::to_string(s));
      }
      lo = std::min(lo, v - e);
      hi = std::max(hi, v + e);
    }
  }
  for (const ReferenceLine& line : chart.lines) {
    requireFinite(line.value, "reference line " + line.label);
    lo = std::min(lo, line.value);
    hi = std::max(hi, line.value);
  }
  const AxisTicks ticks = niceTicks(lo, hi, 6);

  // the legend's width: a swatch and a name per series, a dashed stroke and a name per line
  double legend_w = 0.0;
  for (const std::string& name : chart.series) legend_w += 34.0 + name.size() * kCharWidth;
  for (const ReferenceLine& line : chart.lines) legend_w += 42.0 + line.label.size() * kCharWidth;
  const bool legend = legend_w > 0.0;

  // the layout: one slot per group, bars side by side in its middle 80 %; wide enough for the
  // title (bold 14 px) and the legend
  const double slot_guess = std::max(1, series) * 14.0 + 14.0;
  const double title_w = chart.title.size() * 8.4 + 40.0;
  const double width =
      chart.width > 0.0
          ? chart.width
          : std::max({420.0, kLeft + kRight + groups * slot_guess, title_w, kLeft + legend_w});
  const double plot_w = width - kLeft - kRight;
  const double slot = groups > 0 ? plot_w / groups : plot_w;
  const bool turned = static_cast<double>(longest_label) * kCharWidth > slot * 0.95;
  const double bottom = turned ? kBottomTurned : kBottomFlat;
  const double legend_h = legend ? 20.0 : 0.0;
  const double height = std::max(chart.height, kTop + legend_h + bottom + 120.0);
  const double plot_top = kTop + legend_h;
  const double plot_h = height - plot_top - bottom;
  const auto y = [&](double v) {
    return plot_top + plot_h * (ticks.hi - v) / (ticks.hi - ticks.lo);
  };
  const double bar_w = slot * 0.8 / std::max(1, series);

  std::string svg;
  svg += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + px(width) + "\" height=\"" +
         px(height) + "\" viewBox=\"0 0 " + px(width) + " " + px(height) +
         "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  svg += "<title>" + escapeXml(chart.title) + "</title>\n";
  svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg += "<text x=\"" + px(width / 2) + "\" y=\"22\" text-anchor=\"middle\" font-size=\"14\" "
         "font-weight=\"bold\">" + escapeXml(chart.title) + "</text>\n";

  // legend: a swatch per series, then a dashed stroke per reference line
  double lx = kLeft;
  for (int s = 0; s < series; ++s) {
    svg += "<rect x=\"" + px(lx) + "\" y=\"" + px(kTop - 8) +
           "\" width=\"12\" height=\"12\" fill=\"" + kPalette[s % kPaletteSize] + "\"/>\n";
    svg += "<text x=\"" + px(lx + 16) + "\" y=\"" + px(kTop + 2) + "\">" +
           escapeXml(chart.series[s]) + "</text>\n";
    lx += 34.0 + chart.series[s].size() * kCharWidth;
  }
  for (const ReferenceLine& line : chart.lines) {
    svg += "<line x1=\"" + px(lx) + "\" y1=\"" + px(kTop - 2) + "\" x2=\"" + px(lx + 20) +
           "\" y2=\"" + px(kTop - 2) +
           "\" stroke=\"#2ca02c\" stroke-width=\"2\" stroke-dasharray=\"6 4\"/>\n";
    svg += "<text x=\"" + px(lx + 24) + "\" y=\"" + px(kTop + 2) + "\">" + escapeXml(line.label) +
           "</text>\n";
    lx += 42.0 + line.label.size() * kCharWidth;
  }

  // value axis: grid lines, ticks and their labels, the axis title turned upright
  svg += "<g stroke=\"#dddddd\" stroke-width=\"1\">\n";
  const int steps = static_cast<int>(std::lround((ticks.hi - ticks.lo) / ticks.step));
  for (int i = 0; i <= steps; ++i) {
    const double v = ticks.lo + i * ticks.step;
    svg += "<line x1=\"" + px(kLeft) + "\" y1=\"" + px(y(v)) + "\" x2=\"" + px(width - kRight) +
           "\" y2=\"" + px(y(v)) + "\"/>\n";
  }
  svg += "</g>\n<g text-anchor=\"end\">\n";
  for (int i = 0; i <= steps; ++i) {
    const double v = ticks.lo + i * ticks.step;
    svg += "<line x1=\"" + px(kLeft - 5) + "\" y1=\"" + px(y(v)) + "\" x2=\"" + px(kLeft) +
           "\" y2=\"" + px(y(v)) + "\" stroke=\"black\"/>\n";
    svg += "<text x=\"" + px(kLeft - 8) + "\" y=\"" + px(y(v) + 4) + "\">" +
           tickLabel(v, ticks.step) + "</text>\n";
  }
  svg += "</g>\n";
  svg += "<line x1=\"" + px(kLeft) + "\" y1=\"" + px(plot_top) + "\" x2=\"" + px(kLeft) +
         "\" y2=\"" + px(plot_top + plot_h) + "\" stroke=\"black\"/>\n";
  svg += "<text transform=\"translate(16 " + px(plot_top + plot_h / 2) +
         ") rotate(-90)\" text-anchor=\"middle\">" + escapeXml(chart.y_label) + "</text>\n";

  // bars, error bars and missing values, group by group
  for (int g = 0; g < groups; ++g) {
    const BarGroup& group = chart.groups[g];
    const double x0 = kLeft + g * slot + slot * 0.1;
    for (int s = 0; s < series; ++s) {
      const double x = x0 + s * bar_w;
      if (!group.values[s]) {
        svg += "<text x=\"" + px(x + bar_w / 2) + "\" y=\"" + px(y(0.0) - 3) +
               "\" text-anchor=\"middle\" font-size=\"8\" fill=\"#888888\">n/a</text>\n";
        continue;
      }
      const double v = *group.values[s];
      const double top = std::min(y(v), y(0.0));
      const double h = std::fabs(y(v) - y(0.0));
      svg += "<rect class=\"bar\" x=\"" + px(x) + "\" y=\"" + px(top) + "\" width=\"" +
             px(bar_w * 0.92) +
             "\" height=\"" + px(h) + "\" fill=\"" + kPalette[s % kPaletteSize] + "\"><title>" +
             escapeXml(group.label + ", " + chart.series[s]) + ": " + tickLabel(v, 0.001) +
             "</title></rect>\n";
      if (!group.errors.empty() && group.errors[s]) {
        const double e = std::fabs(*group.errors[s]);
        const double cx = x + bar_w * 0.46;
        const double cap = std::min(4.0, bar_w * 0.3);
        svg += "<g stroke=\"black\" stroke-width=\"1\">";
        svg += "<line x1=\"" + px(cx) + "\" y1=\"" + px(y(v - e)) + "\" x2=\"" + px(cx) +
               "\" y2=\"" + px(y(v + e)) + "\"/>";
        svg += "<line x1=\"" + px(cx - cap) + "\" y1=\"" + px(y(v + e)) + "\" x2=\"" +
               px(cx + cap) + "\" y2=\"" + px(y(v + e)) + "\"/>";
        svg += "<line x1=\"" + px(cx - cap) + "\" y1=\"" + px(y(v - e)) + "\" x2=\"" +
               px(cx + cap) + "\" y2=\"" + px(y(v - e)) + "\"/>";
        svg += "</g>\n";
      }
    }
    // the group's label under the plot, turned when the labels are wider than a slot
    const double lx = kLeft + (g + 0.5) * slot;
    const double ly = plot_top + plot_h + 16;
    if (turned) {
      svg += "<text transform=\"translate(" + px(lx) + " " + px(ly) +
             ") rotate(-40)\" text-anchor=\"end\">" + escapeXml(group.label) + "</text>\n";
    } else {
      svg += "<text x=\"" + px(lx) + "\" y=\"" + px(ly) + "\" text-anchor=\"middle\">" +
             escapeXml(group.label) + "</text>\n";
    }
  }

  // the zero line, then the reference lines over the bars (named in the legend)
  svg += "<line x1=\"" + px(kLeft) + "\" y1=\"" + px(y(0.0)) + "\" x2=\"" + px(width - kRight) +
         "\" y2=\"" + px(y(0.0)) + "\" stroke=\"black\"/>\n";
  for (const ReferenceLine& line : chart.lines) {
    svg += "<line x1=\"" + px(kLeft) + "\" y1=\"" + px(y(line.value)) + "\" x2=\"" +
           px(width - kRight) + "\" y2=\"" + px(y(line.value)) +
           "\" stroke=\"#2ca02c\" stroke-width=\"2\" stroke-dasharray=\"6 4\"/>\n";
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace glissade::analysis
