// The experimenter's script: every action read with its fields, and every mistake an error
// naming the file, the line and the value.
#include "study/experimenter_script.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "glissade/io/input_error.h"

namespace glissade::study {
namespace {

std::string write(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/experimenter_script_" + name + ".yaml";
  std::ofstream(path) << text;
  return path;
}

TEST(ExperimenterScript, ReadsEveryAction) {
  const auto actions = loadExperimenterScript(write("all", R"(actions:
  - {trial: 0, t: 0.4, action: pause, for_s: 0.3}
  - {trial: 0, t: 0.8, action: repeat, reason: the participant sneezed}
  - {trial: 2, t: 1.5, action: key, colour: blue}
  - {trial: 3, t: 0, action: abort, reason: unwell}
)"));
  ASSERT_EQ(actions.size(), 4u);
  EXPECT_EQ(actions[0].kind, ExperimenterActionKind::kPause);
  EXPECT_DOUBLE_EQ(actions[0].for_s, 0.3);
  EXPECT_DOUBLE_EQ(actions[0].t, 0.4);
  EXPECT_EQ(actions[1].kind, ExperimenterActionKind::kRepeat);
  EXPECT_EQ(actions[1].reason, "the participant sneezed");
  EXPECT_EQ(actions[2].kind, ExperimenterActionKind::kKey);
  EXPECT_EQ(actions[2].trial, 2);
  EXPECT_EQ(actions[2].colour, "blue");
  EXPECT_EQ(actions[2].line, 4);
  EXPECT_EQ(actions[3].kind, ExperimenterActionKind::kAbort);
  EXPECT_EQ(actions[3].trial, 3);
}

TEST(ExperimenterScript, MistakesNameTheLineAndTheValue) {
  struct Case {
    const char* text;
    const char* expected;  // in the message, beside the file and line 2
  };
  for (const Case& c : {Case{"  - {trial: 0, t: 0.4, action: jump}\n", "jump"},
                        Case{"  - {trial: -1, t: 0.4, action: pause, for_s: 1}\n", "-1"},
                        Case{"  - {trial: 0, t: 0.4, action: abort, reason: ''}\n", "reason"},
                        Case{"  - {trial: 0, t: 0.4, action: pause, for_s: 100}\n", "100"},
                        Case{"  - {trial: 0, t: 0.4, action: pause, for_s: 1, reason: x}\n", "reason"},
                        Case{"  - {trial: 0, t: nan, action: pause, for_s: 1}\n", "nan"},
                        Case{"  - {t: 0.4, action: pause, for_s: 1}\n", "trial"}}) {
    const std::string path = write("bad", std::string("actions:\n") + c.text);
    try {
      loadExperimenterScript(path);
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path + ":2"), std::string::npos) << what;
      EXPECT_NE(what.find(c.expected), std::string::npos) << what;
    }
  }
  EXPECT_THROW(loadExperimenterScript(write("none", "steps: []\n")), InputError);
  EXPECT_THROW(loadExperimenterScript(::testing::TempDir() + "/no-such-script.yaml"), InputError);
}

}  // namespace
}  // namespace glissade::study
