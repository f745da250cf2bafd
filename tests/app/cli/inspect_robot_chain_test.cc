// `glissade inspect --robot FILE --base LINK --tip LINK --task-space ...`: a URDF with a gripper
// (two fingers below the hand, one a mimic) needs --tip, and every bad description exits with
// code 2 and a message naming the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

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
