// `glissade inspect --robot FILE --base LINK --tip LINK --task-space ...`: a URDF with a gripper
// (two fingers below the hand, one a mimic) needs --tip, and every bad description exits with
// code 2 and a message naming the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "app/run_glissade.h"
#include "test_directory.h"

namespace glissade {
namespace {

// A 3-joint arm (revolute, prismatic, continuous), a hand, two fingers on prismatic joints.
constexpr char kGripperArmUrdf[] = R"(<robot name="gripper_arm">
  <link name="base"/><link name="a"/><link name="b"/><link name="c"/><link name="hand"/>
  <link name="left"><collision><geometry><box size="0.02 0.02 0.05"/></geometry></collision></link>
  <link name="right"><collision><geometry><box size="0.02 0.02 0.05"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
  <joint name="j2" type="prismatic"><parent link="a"/><child link="b"/><origin xyz="0 0 0.2"/>
    <axis xyz="1 0 0"/><limit lower="0" upper="0.3" velocity="0.2" effort="100"/></joint>
  <joint name="j3" type="continuous"><parent link="b"/><child link="c"/><origin xyz="0.3 0 0"/>
    <axis xyz="0 1 0"/></joint>
  <joint name="h" type="fixed"><parent link="c"/><child link="hand"/><origin xyz="0.1 0 0"/></joint>
  <joint name="fl" type="prismatic"><parent link="hand"/><child link="left"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" velocity="0.1" effort="10"/></joint>
  <joint name="fr" type="prismatic"><parent link="hand"/><child link="right"/><axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" velocity="0.1" effort="10"/><mimic joint="fl"/></joint>
</robot>
)";

// A parallel-linkage arm: the mimic joint j2m keeps link b2 level (-j3 + 0.1) between j2 and j3.
constexpr char kLinkageArmUrdf[] = R"(<robot name="linkage_arm">
  <link name="base"/>
  <link name="a"><collision><origin xyz="0 0 0.1"/><geometry><box size="0.06 0.06 0.2"/></geometry></collision></link>
  <link name="b"><collision><origin xyz="0.15 0 0"/><geometry><box size="0.3 0.05 0.05"/></geometry></collision></link>
  <link name="b2"><collision><origin xyz="0.03 0 0"/><geometry><box size="0.06 0.05 0.05"/></geometry></collision></link>
  <link name="c"><collision><origin xyz="0.12 0 0"/><geometry><box size="0.25 0.04 0.04"/></geometry></collision></link>
  <link name="tool"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" velocity="1" effort="100"/></joint>
  <joint name="j2" type="revolute"><parent link="a"/><child link="b"/><origin xyz="0 0 0.2" rpy="0 -0.8 0"/>
    <axis xyz="0 1 0"/><limit lower="-1" upper="1" velocity="1" effort="100"/></joint>
  <joint name="j2m" type="revolute"><parent link="b"/><child link="b2"/><origin xyz="0.3 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-1.5" upper="1.5" velocity="1" effort="50"/>
    <mimic joint="j3" multiplier="-1" offset="0.1"/></joint>
  <joint name="j3" type="revolute"><parent link="b2"/><child link="c"/><origin xyz="0.06 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-1.8" upper="1.8" velocity="1" effort="100"/></joint>
  <joint name="t" type="fixed"><parent link="c"/><child link="tool"/><origin xyz="0.25 0 0"/></joint>
</robot>
)";

class InspectRobotChain : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = glissade::testing::freshTestDirectory(); }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }

  // `glissade inspect ARGS` with the cache in the test's directory: exit code and stderr.
  std::pair<int, std::string> inspectWith(const std::string& args) const {
    return testing::runGlissade("inspect " + args);
  }

  std::filesystem::path dir_;
};

TEST_F(InspectRobotChain, AGripperNeedsATipAndTheChainThenLoads) {
  const std::string urdf = write("gripper_arm.urdf", kGripperArmUrdf);
  const auto [code, err] = inspectWith("--robot " + urdf + " --task-space translation");
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find(urdf + ": tip: (missing): expected a tip link (--tip LINK"), std::string::npos) << err;
  EXPECT_NE(err.find("the leaves left, right; below hand they branch"), std::string::npos) << err;

  const auto [ok, out] = testing::runShell(testing::glissadeCommand(
      "inspect --robot " + urdf + " --tip hand --task-space translation --q 0.3,0.1,0.5 2>&1"));
  EXPECT_EQ(ok, 0) << out;
  EXPECT_NE(out.find("prismatic"), std::string::npos) << out;

  // a twist task needs 6 joints: the error says how to ask for a translation task
  const auto [twist, twist_err] = inspectWith("--robot " + urdf + " --tip hand");
  EXPECT_EQ(twist, 2);
  EXPECT_NE(twist_err.find("--task-space translation"), std::string::npos) << twist_err;
  // --tip with a scene, an unknown task space, a tip that is not a link
  EXPECT_EQ(inspectWith("--scene ch3-zones --tip hand").first, 2);
  EXPECT_EQ(inspectWith("--robot " + urdf + " --tip hand --task-space sideways").first, 2);
  const auto [unknown, unknown_err] = inspectWith("--robot " + urdf + " --tip nowhere --task-space translation");
  EXPECT_EQ(unknown, 2);
  EXPECT_NE(unknown_err.find(urdf + ": tip: nowhere: expected a link of the URDF"), std::string::npos) << unknown_err;
}

TEST_F(InspectRobotChain, AMimicJointInTheChainFollowsItsLeaderInInspectAndInARun) {
  const std::string urdf = write("linkage.urdf", kLinkageArmUrdf);
  const auto [code, out] = testing::runGlissadeOut("inspect --robot " + urdf +
                                                   " --task-space translation --q 0.2,0.5,0.7");
  ASSERT_EQ(code, 0) << out;
  const nlohmann::json r = nlohmann::json::parse(out);
  ASSERT_EQ(r["joints"].size(), 3u);  // j1, j2, j3: the mimic has no coordinate of its own
  ASSERT_EQ(r["coupled_joints"].size(), 1u);
  EXPECT_EQ(r["coupled_joints"][0]["name"], "j2m");
  EXPECT_EQ(r["coupled_joints"][0]["leader"], "j3");
  EXPECT_NEAR(r["coupled_joints"][0]["position"].get<double>(), -0.7 + 0.1, 1e-12);
  // j3's limits: its own [-1.8, 1.8] and the mimic's [-1.5, 1.5] at -j3 + 0.1: [-1.4, 1.6]
  EXPECT_NEAR(r["joints"][2]["to_lower"].get<double>(), 0.7 + 1.4, 1e-12);
  EXPECT_NEAR(r["joints"][2]["to_upper"].get<double>(), 1.6 - 0.7, 1e-12);

  // headless runs with dynamics, a table under the arm: the operator reaches a target, and
  // one past j3's folded limit 1.6 finds the limit held (the joint-limit limitation is the
  // mimic's), the mimic's link among the links kept clear
  for (const std::string target : {"[0.52, 0.13, 0.34]", "[0.4, 0.2, 0.15]"}) {
    const bool reachable = target == "[0.52, 0.13, 0.34]";
    const std::string scene = write("linkage.yaml", R"(name: linkage
robot: {file: linkage.urdf, task_space: translation}
start: [0.0, 0.3, 0.6]
obstacles:
  - {name: table, shape: box, size: [1.0, 1.0, 0.04], pose: {xyz: [0.4, 0.0, -0.08]}}
task:
  - {name: target, position: )" + target + R"(, tolerance: 0.03}
)");
    const std::string run_dir = (dir_ / (reachable ? "reach" : "limit")).string();
    const auto [run_code, run_err] = testing::runGlissade("run --scene " + scene + " --mode tr-tr --input operator "
                                                          "--duration 6 --out " + run_dir);
    ASSERT_EQ(run_code, 0) << run_err;
    std::ifstream in(run_dir + "/summary.json");
    const nlohmann::json summary = nlohmann::json::parse(in);
    EXPECT_EQ(summary["completed"].get<bool>(), reachable) << summary.dump(2);
    EXPECT_EQ(summary["contacts"].get<int>(), 0) << summary.dump(2);
    EXPECT_GE(summary["min_clearance_m"].get<double>(), 0.0) << summary.dump(2);
    // j3 from the trace: never past 1.6, and pressed against it when the target is past it
    std::ifstream trace(run_dir + "/trace.csv");
    std::string line;
    std::getline(trace, line);
    ASSERT_EQ(line.rfind("t,q1,q2,q3,", 0), 0u) << line;
    double q3_max = -10.0;
    while (std::getline(trace, line)) {
      std::stringstream row(line);
      std::string cell;
      for (int k = 0; k < 4; ++k) std::getline(row, cell, ',');
      q3_max = std::max(q3_max, std::stod(cell));
    }
    EXPECT_LE(q3_max, 1.6 + 1e-3);
    if (!reachable) {
      EXPECT_GT(q3_max, 1.5);
    }
  }
}

TEST_F(InspectRobotChain, BadDescriptionsExitWithCode2NamingTheFile) {
  const std::string xacro = write("arm.urdf.xacro", "<robot name=\"a\" xmlns:xacro=\"x\"/>\n");
  const auto [code, err] = inspectWith("--robot " + xacro);
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find(xacro + ": file: "), std::string::npos) << err;
  EXPECT_NE(err.find("`xacro arm.urdf.xacro > arm.urdf`"), std::string::npos) << err;

  std::string floating = kGripperArmUrdf;
  floating.replace(floating.find("\"j3\" type=\"continuous\""), 22, "\"j3\" type=\"floating\"");
  const std::string floating_urdf = write("floating.urdf", floating);
  const auto [fcode, ferr] = inspectWith("--robot " + floating_urdf + " --tip hand --task-space translation");
  EXPECT_EQ(fcode, 2);
  EXPECT_NE(ferr.find(floating_urdf + ":"), std::string::npos) << ferr;
  EXPECT_NE(ferr.find("joint j3: type: floating: expected revolute, continuous, prismatic or fixed"),
            std::string::npos) << ferr;

  std::string missing = kGripperArmUrdf;
  missing.replace(missing.find("<box size=\"0.02 0.02 0.05\"/>"), 28,
                  "<mesh filename=\"package://no_such_description/meshes/finger.stl\"/>");
  const std::string missing_urdf = write("missing.urdf", missing);
  const auto [mcode, merr] = testing::runShell("env -u ROS_PACKAGE_PATH -u AMENT_PREFIX_PATH " +
                                               testing::glissadeCommand("inspect --robot " + missing_urdf +
                                                                        " --tip hand --task-space translation") +
                                               " 2>&1 >/dev/null");
  EXPECT_EQ(mcode, 2);
  EXPECT_NE(merr.find(missing_urdf + ":3: link left: collision 0 mesh: package://no_such_description/"),
            std::string::npos) << merr;
}

}  // namespace
}  // namespace glissade
