// Command CSV files: rows held until the next; every mistake names file, line and column.
#include "glissade/io/command_script.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "glissade/io/input_error.h"
#include "test_directory.h"

namespace glissade {
namespace {

using glissade::testing::testDirectory;

std::string writeCsv(const std::string& text) {
  const std::string path = testDirectory() + "/commands.csv";
  std::ofstream(path) << text;
  return path;
}

std::string errorOf(const std::string& text, int dim) {
  try {
    CommandScript::load(writeCsv(text), dim);
  } catch (const InputError& e) {
    const std::string what = e.what();
    return what.substr(what.find("commands.csv"));
  }
  return "";
}

TEST(CommandScript, RowsAreHeldUntilTheNext) {
  const CommandScript s =
      CommandScript::load(writeCsv("t,vx,vy,vz,wx,wy,wz\n0.5,0.1,0,0,0,0,0\n1.0,0,0.2,0,0,0,0.3\n"), 6);
  EXPECT_EQ(s.at(0.2).norm(), 0.0);
  EXPECT_DOUBLE_EQ(s.at(0.7)[0], 0.1);
  EXPECT_DOUBLE_EQ(s.at(5.0)[1], 0.2);
  EXPECT_DOUBLE_EQ(s.at(5.0)[5], 0.3);
  EXPECT_DOUBLE_EQ(s.endTime(), 1.0);
  const CommandScript three = CommandScript::load(writeCsv("0,0.1,0.2,0.3\n"), 3);
  EXPECT_EQ(three.at(1.0).size(), 3);
}

TEST(CommandScript, MistakesNameLineColumnAndValue) {
  EXPECT_EQ(errorOf("t,vx,vy,vz\n0,0.1,abc,0\n", 3), "commands.csv:2: vy: abc: expected a finite number");
  EXPECT_EQ(errorOf("0,0.1,0,0\n0,0.2,0,0\n", 3), "commands.csv:2: t: 0: expected a time after the previous row's");
  EXPECT_EQ(errorOf("0,0.1,0\n", 3), "commands.csv:1: row: 3 columns: expected 4 columns (t,vx,vy,vz)");
  EXPECT_EQ(errorOf("0,nan,0,0\n", 3), "commands.csv:1: vx: nan: expected a finite number");
  EXPECT_EQ(errorOf("t,vx\n", 3), "commands.csv:1: rows: (missing): expected at least one command row");
  // out of range rows are refused at the boundary, not every tick
  EXPECT_EQ(errorOf("0,9,0,0\n", 3), "commands.csv:1: vx,vy,vz: 9.000000 m/s: expected a speed of at most 2.000000 m/s");
  // a first row is a header only if it names the columns: a typo is an error, not a header
  EXPECT_EQ(errorOf("0x,0.1,0,0\n", 3), "commands.csv:1: t: 0x: expected a finite number");
  // a trailing comma is an empty fifth cell, not nothing
  EXPECT_EQ(errorOf("0,0.1,0,0,\n", 3), "commands.csv:1: row: 5 columns: expected 4 columns (t,vx,vy,vz)");
}

}  // namespace
}  // namespace glissade
