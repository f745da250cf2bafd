// CSV rows: every comma ends a cell, cells are trimmed, and numbers read whole, finite and
// independent of the locale (checked against strtod under the C locale).
#include "glissade/io/csv_row.h"

#include <gtest/gtest.h>

#include <clocale>
#include <cstdlib>
#include <string>
#include <vector>

namespace glissade {
namespace {

using Cells = std::vector<std::string>;

TEST(CsvRow, EveryCommaEndsACellAndCellsAreTrimmed) {
  EXPECT_EQ(splitCsvRow("t,vx , vy,\tvz\r"), (Cells{"t", "vx", "vy", "vz"}));
  EXPECT_EQ(splitCsvRow("a,b,"), (Cells{"a", "b", ""}));
  EXPECT_EQ(splitCsvRow(",,"), (Cells{"", "", ""}));
  EXPECT_EQ(splitCsvRow(""), (Cells{""}));
  EXPECT_EQ(splitCsvRow("  "), (Cells{""}));
  EXPECT_EQ(splitCsvRow("0.5"), (Cells{"0.5"}));
}

TEST(CsvRow, NumbersReadAsStrtodReadsThemUnderTheCLocale) {
  for (const char* text : {"0", "1", "-0.25", "+3e-2", "1e300", ".5", "-.5", "5.", "2.5E+3",
                           "0.1", "123456789.123456789", "4.9e-324"}) {
    double v = -1.0;
    ASSERT_TRUE(parseFiniteNumber(text, &v)) << text;
    EXPECT_EQ(v, std::strtod(text, nullptr)) << text;
  }
}

TEST(CsvRow, AnythingButAWholeFiniteNumberIsRefusedAndLeavesTheValue) {
  for (const char* text : {"", " ", "+", "-", "+-1", "++1", "abc", "0x", "0x10", "1,5", "1 2", "1e",
                           "nan", "NaN", "inf", "-inf", "infinity", "1e999", "-1e999", " 1"}) {
    double v = 42.0;
    EXPECT_FALSE(parseFiniteNumber(text, &v)) << '"' << text << '"';
    EXPECT_EQ(v, 42.0) << text;
  }
}

TEST(CsvRow, ADecimalCommaLocaleChangesNothing) {
  // where a locale with a decimal comma is installed, strtod reads "0.5" as 0 under it
  const char* set = nullptr;
  for (const char* name : {"de_DE.UTF-8", "fr_FR.UTF-8", "de_DE.utf8", "fr_FR.utf8"}) {
    if ((set = std::setlocale(LC_NUMERIC, name)) != nullptr) break;
  }
  if (set != nullptr) {
    EXPECT_NE(std::strtod("0.5", nullptr), 0.5) << set;
  }
  double v = 0.0;
  EXPECT_TRUE(parseFiniteNumber("0.5", &v));
  EXPECT_EQ(v, 0.5);
  EXPECT_FALSE(parseFiniteNumber("0,5", &v));
  std::setlocale(LC_NUMERIC, "C");
}

}  // namespace
}  // namespace glissade
