// trace.csv: the header, and every number read back exactly as it was in the tick.
#include "output/trace_writer.h"

#include <gtest/gtest.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "test_directory.h"

namespace glissade {
namespace {

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  std::string f;
  while (std::getline(s, f, ',')) out.push_back(f);
  return out;
}

TEST(TraceWriter, NumbersReadBackExactly) {
  RobotModel robot;
  robot.task_space = TaskSpace::kTwist;
  robot.joints.resize(6);
  robot.links.resize(6);
  const std::string path = glissade::testing::freshTestDirectory() + "/trace.csv";
  std::mt19937_64 rng(5);
  std::vector<SimulationStep> steps;
  {
    TraceWriter trace(path, robot);
    // more than two of the writer's blocks, the last one partly filled
    for (int k = 0; k < 2 * TraceWriter::kBlockTicks + 77; ++k) {
      SimulationStep s;
      s.t = 0.002 * (k + 1);
      s.q = VectorQ::Zero(6);
      s.qd = VectorQ::Zero(6);
      s.v_user = VectorT::Zero(6);
      s.v_executed = VectorT::Zero(6);
      // awkward doubles: any bit pattern of a finite number, thirds, subnormals, signed zeros
      for (VectorQ* v : {&s.q, &s.qd}) {
        for (int i = 0; i < 6; ++i) {
          double x;
          do {
            const std::uint64_t bits = rng();
            std::memcpy(&x, &bits, sizeof x);
          } while (!std::isfinite(x));
          (*v)[i] = x;
        }
      }
      for (int i = 0; i < 6; ++i) s.v_user[i] = (i + 1) / 3.0 * (k % 2 ? -1 : 1);
      s.v_executed << 4.9e-324, -0.0, 1e300, -1e-300, 0.1, 123456789.123456789;
      s.X_W_E = Eigen::Translation3d(0.1 * k, 1.0 / 7.0, -2.0 / 3.0) * Eigen::AngleAxisd(0.01 * k, Eigen::Vector3d::UnitZ());
      s.min_clearance = 0.25 / (k + 1);
      s.active_limitations = k % 5;
      s.in_contact = k % 7 == 0;
      s.status = FilterStatus::kSliding;
      trace.write(s, FilterMode::kTtRr);
      steps.push_back(s);
    }
  }
  std::ifstream in(path);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  const std::vector<std::string> header = fields(line);
  ASSERT_EQ(header.size(), 1u + 6 + 6 + 6 + 6 + 8 + 4);
  EXPECT_EQ(header.front(), "t");
  EXPECT_EQ(header.back(), "mode");
  for (const SimulationStep& s : steps) {
    ASSERT_TRUE(std::getline(in, line));
    const std::vector<std::string> f = fields(line);
    ASSERT_EQ(f.size(), header.size()) << line;
    EXPECT_NEAR(std::strtod(f[0].c_str(), nullptr), s.t, 0.5e-4);
    std::size_t c = 1;
    auto exact = [&](double x) {
      const double read = std::strtod(f[c].c_str(), nullptr);
      EXPECT_EQ(std::memcmp(&read, &x, sizeof x), 0) << header[c] << ": " << f[c] << " for " << x;
      ++c;
    };
    for (int i = 0; i < 6; ++i) exact(s.q[i]);
    for (int i = 0; i < 6; ++i) exact(s.qd[i]);
    for (int i = 0; i < 6; ++i) exact(s.v_user[i]);
    for (int i = 0; i < 6; ++i) exact(s.v_executed[i]);
    const Eigen::Quaterniond q(s.X_W_E.linear());
    for (double x : {s.X_W_E.translation().x(), s.X_W_E.translation().y(), s.X_W_E.translation().z(),
                     q.w(), q.x(), q.y(), q.z(), s.min_clearance}) {
      exact(x);
    }
    EXPECT_EQ(f[c++], std::to_string(s.active_limitations));
    EXPECT_EQ(f[c++], s.in_contact ? "1" : "0");
    EXPECT_EQ(f[c++], "sliding");
    EXPECT_EQ(f[c++], "tt-rr");
  }
  EXPECT_FALSE(std::getline(in, line));
}

RobotModel threeJointArm() {
  RobotModel robot;
  robot.task_space = TaskSpace::kTranslation;
  robot.joints.resize(3);
  robot.links.resize(3);
  return robot;
}

SimulationStep stepAt(int k) {
  SimulationStep s;
  s.t = 0.002 * (k + 1);
  s.q = VectorQ::Constant(3, 0.001 * k);
  s.qd = VectorQ::Zero(3);
  s.v_user = VectorT::Zero(3);
  s.v_executed = VectorT::Zero(3);
  return s;
}

long lineCount(const std::string& path) {
  std::ifstream in(path);
  long lines = 0;
  std::string line;
  while (std::getline(in, line)) ++lines;
  return lines;
}

TEST(TraceWriter, FlushPutsEveryRowQueuedSoFarOnDisk) {
  const std::string path = glissade::testing::freshTestDirectory() + "/trace.csv";
  TraceWriter trace(path, threeJointArm());
  int k = 0;
  // a partial block, a block and a bit, exactly two blocks
  for (const int rows : {5, TraceWriter::kBlockTicks + 3, 2 * TraceWriter::kBlockTicks}) {
    for (int i = 0; i < rows; ++i) trace.write(stepAt(k++), FilterMode::kTrTr);
    trace.flush();
    EXPECT_EQ(lineCount(path), 1 + k) << "after " << k << " rows";
  }
  // the rows in the order written
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  for (int i = 0; i < k; ++i) {
    ASSERT_TRUE(std::getline(in, line));
    EXPECT_EQ(std::strtod(line.c_str() + line.find(',') + 1, nullptr), 0.001 * i) << line;
  }
  trace.close();
  trace.close();  // a second close does nothing
  EXPECT_EQ(lineCount(path), 1 + k);
  EXPECT_THROW(trace.write(stepAt(k), FilterMode::kTrTr), std::logic_error);
}

TEST(TraceWriter, TheDestructorWritesWhatIsLeft) {
  const std::string path = glissade::testing::freshTestDirectory() + "/trace.csv";
  {
    TraceWriter trace(path, threeJointArm());
    for (int k = 0; k < TraceWriter::kBlockTicks + 10; ++k) trace.write(stepAt(k), FilterMode::kStop);
  }
  EXPECT_EQ(lineCount(path), 1 + TraceWriter::kBlockTicks + 10);
}

TEST(TraceWriter, AFullDiskIsReportedByCloseWithTheFile) {
  // /dev/full takes the open and fails every write with ENOSPC, as a full disk does
  TraceWriter trace("/dev/full", threeJointArm());
  for (int k = 0; k < 3 * TraceWriter::kBlockTicks; ++k) trace.write(stepAt(k), FilterMode::kTrTr);
  try {
    trace.close();
    FAIL() << "a trace on a full disk closed without an error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("/dev/full: ", 0), 0u) << what;
    EXPECT_NE(what.find(std::strerror(ENOSPC)), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace glissade
