// The SVG bar charts of the study report: the axis ticks, the escaping of labels, the bars
// drawn where the values say, and documents that an XML parser reads.
#include "analysis/svg_chart.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <random>
#include <regex>
#include <stdexcept>
#include <string>

#include "app/test_files.h"

namespace glissade::analysis {
namespace {

// Whether Python's XML parser reads the file (the check a browser's parser would make).
bool parsesAsXml(const std::string& path) {
  const std::string command =
      "/usr/bin/python3 -c \"import xml.dom.minidom,sys; xml.dom.minidom.parse(sys.argv[1])\" '" +
      path + "'";
  return std::system(command.c_str()) == 0;
}

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = glissade::testing::testDirectory("svg_") + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(NiceTicks, CoverTheRangeWithRoundSteps) {
  // a seeded sweep: the ticks cover the range, the step is 1, 2 or 5 times a power of ten, and
  // there are between 2 and 12 steps for a target of 5
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> exponent(-3.0, 4.0);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    const double scale = std::pow(10.0, exponent(rng));
    double a = unit(rng) * scale;
    double b = unit(rng) * scale;
    if (a > b) std::swap(a, b);
    const AxisTicks t = niceTicks(a, b, 5);
    SCOPED_TRACE("range [" + std::to_string(a) + ", " + std::to_string(b) + "]");
    EXPECT_LE(t.lo, a + 1e-9 * scale);
    EXPECT_GE(t.hi, b - 1e-9 * scale);
    const double mantissa = t.step / std::pow(10.0, std::floor(std::log10(t.step) + 1e-12));
    EXPECT_TRUE(std::fabs(mantissa - 1.0) < 1e-9 || std::fabs(mantissa - 2.0) < 1e-9 ||
                std::fabs(mantissa - 5.0) < 1e-9)
        << "step " << t.step;
    const double steps = (t.hi - t.lo) / t.step;
    EXPECT_NEAR(steps, std::round(steps), 1e-6);
    EXPECT_GE(steps, 2.0 - 1e-9);
    EXPECT_LE(steps, 12.0 + 1e-9);
  }
}

TEST(NiceTicks, KnownRangesAndDegenerateOnes) {
  const AxisTicks t = niceTicks(0.0, 127.38, 5);
  EXPECT_DOUBLE_EQ(t.step, 50.0);
  EXPECT_DOUBLE_EQ(t.lo, 0.0);
  EXPECT_DOUBLE_EQ(t.hi, 150.0);
  const AxisTicks negative = niceTicks(-42.0, 25.0, 5);
  EXPECT_DOUBLE_EQ(negative.step, 20.0);
  EXPECT_DOUBLE_EQ(negative.lo, -60.0);
  EXPECT_DOUBLE_EQ(negative.hi, 40.0);
  const AxisTicks zero = niceTicks(0.0, 0.0, 5);
  EXPECT_LT(zero.lo, zero.hi);
  const AxisTicks nan = niceTicks(std::numeric_limits<double>::quiet_NaN(), 1.0, 5);
  EXPECT_DOUBLE_EQ(nan.lo, 0.0);
  EXPECT_DOUBLE_EQ(nan.hi, 1.0);
}

TEST(EscapeXml, ReplacesMarkupAndDropsForbiddenControls) {
  EXPECT_EQ(escapeXml("a<b & \"c\" > 'd'"), "a&lt;b &amp; &quot;c&quot; &gt; &apos;d&apos;");
  EXPECT_EQ(escapeXml(std::string("x\x01y\tz\n", 7)), "xy\tz\n");
  EXPECT_EQ(escapeXml("V.S.D. \xC2\xB1 SD"), "V.S.D. \xC2\xB1 SD");  // UTF-8 kept
}

TEST(RenderSvg, WritesWellFormedXmlWithEscapedLabels) {
  BarChart chart;
  chart.title = "times <&> \"quoted\" 'single'";
  chart.y_label = "time [s] & more";
  chart.series = {"tr-tr <a>", "stop & go"};
  chart.groups = {{"P01 <x>", {12.5, 40.0}, {}},
                  {"P&02", {std::nullopt, -3.0}, {}},
                  {"mean \xC2\xB1 SD", {12.5, 18.5}, {1.0, 30.4}}};
  chart.lines = {{0.0, "reference <0>"}};
  const std::string svg = renderSvg(chart);
  EXPECT_EQ(svg.find("<a>"), std::string::npos);
  EXPECT_NE(svg.find("tr-tr &lt;a&gt;"), std::string::npos);
  EXPECT_NE(svg.find("P&amp;02"), std::string::npos);
  EXPECT_NE(svg.find("n/a"), std::string::npos);  // the missing value is marked, not drawn
  const std::string path = writeTemp("chart.svg", svg);
  EXPECT_TRUE(parsesAsXml(path)) << svg;
}

TEST(RenderSvg, BarHeightsAreProportionalToTheValues) {
  BarChart chart;
  chart.series = {"only"};
  chart.groups = {{"a", {10.0}, {}}, {"b", {20.0}, {}}, {"c", {40.0}, {}}};
  const std::string svg = renderSvg(chart);
  // the bars' heights, in the order drawn
  const std::regex bar(
      "<rect class=\"bar\" x=\"[0-9.]+\" y=\"[0-9.]+\" width=\"[0-9.]+\" height=\"([0-9.]+)\"");
  std::vector<double> heights;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), bar); it != std::sregex_iterator();
       ++it) {
    heights.push_back(std::stod((*it)[1]));
  }
  ASSERT_EQ(heights.size(), 3u);
  EXPECT_NEAR(heights[1] / heights[0], 2.0, 1e-3);
  EXPECT_NEAR(heights[2] / heights[0], 4.0, 1e-3);
}

TEST(RenderSvg, ManyLongLabelsAndEmptyChartsStillParse) {
  BarChart chart;
  chart.title = "long labels";
  chart.series = {"a", "b", "c"};
  for (int i = 0; i < 30; ++i) {
    chart.groups.push_back({"participant-with-a-long-name-" + std::to_string(i),
                            {i * 1.5, -i * 0.5, std::nullopt},
                            {0.5, std::nullopt, std::nullopt}});
  }
  EXPECT_TRUE(parsesAsXml(writeTemp("long.svg", renderSvg(chart))));
  EXPECT_NE(renderSvg(chart).find("rotate(-40)"), std::string::npos);
  EXPECT_TRUE(parsesAsXml(writeTemp("empty.svg", renderSvg(BarChart{}))));
}

TEST(RenderSvg, RefusesMismatchedGroupsAndNonFiniteValues) {
  BarChart chart;
  chart.series = {"a", "b"};
  chart.groups = {{"g", {1.0}, {}}};
  EXPECT_THROW(renderSvg(chart), std::invalid_argument);
  chart.groups = {{"g", {1.0, 2.0}, {1.0}}};
  EXPECT_THROW(renderSvg(chart), std::invalid_argument);
  chart.groups = {{"g", {1.0, std::numeric_limits<double>::infinity()}, {}}};
  EXPECT_THROW(renderSvg(chart), std::invalid_argument);
}

}  // namespace
}  // namespace glissade::analysis
