// The OFF count check that guards assimp's OFF reader.
#include "glissade/engine/off_header.h"

#include <gtest/gtest.h>

#include <string>

#include "engine/file_check.h"
#include "glissade/engine/input_error.h"
#include "glissade/engine/mesh_file.h"

namespace glissade {
namespace {

const std::string kTetrahedron = "OFF\n# a comment\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
                                 "3 0 1 2\n3 0 1 3\n3 0 2 3\n3 1 2 3\n";

using testing::writeTempFile;

// The message of the InputError that checkOffFile throws, or "" when it throws none
std::string refusal(const std::string& bytes) {
  return testing::refusalOf([](const std::string& path) { checkOffFile(path); }, "off_header_test.off", bytes);
}

TEST(OffHeader, ReadsTheCountsOfAValidFileWhichAssimpThenReads) {
  const std::string path = writeTempFile("tetra.off", kTetrahedron);
  const OffCounts counts = checkOffFile(path);
  EXPECT_EQ(counts.vertices, 4);
  EXPECT_EQ(counts.faces, 4);
  EXPECT_EQ(readMeshFile(path, false).triangles.size(), 4u);
}

TEST(OffHeader, RefusesCountsTheFileCannotHold) {
  // 4 vertices and 4 faces need 16 values; the faces are missing
  std::string message = refusal("OFF\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n");
  EXPECT_NE(message.find("off_header_test.off"), std::string::npos) << message;
  EXPECT_NE(message.find("4 vertices, 4 faces"), std::string::npos) << message;
  EXPECT_NE(message.find("it has 12 values after them, 16 needed"), std::string::npos) << message;
  // the fuzzer's input: "OFF4 555...5" declares 4 vertices and more faces than an int64 holds
  message = refusal("OFF4 " + std::string(80, '5') + "4.0");
  EXPECT_NE(message.find("4 vertices, 9223372036854775807 faces"), std::string::npos) << message;
  EXPECT_NE(message.find("at most 1e9"), std::string::npos) << message;
  // without the keyword assimp reads the first words as the counts: the same check applies
  message = refusal("5555555002153233344269\r0707\r0707\n");
  EXPECT_NE(message.find("9223372036854775807 vertices, 707 faces"), std::string::npos) << message;
  message = refusal("4 4 6\n0 0 0\n1 0 0\n");
  EXPECT_NE(message.find("it has 6 values after them, 16 needed"), std::string::npos) << message;
  // and a file without the keyword whose counts it can hold passes the check
  const std::string bare = writeTempFile("bare.off", kTetrahedron.substr(4));
  EXPECT_EQ(checkOffFile(bare).faces, 4);
}

TEST(OffHeader, LeavesWhatItDoesNotRecogniseToAssimp) {
  EXPECT_EQ(refusal("OFF BINARY\n\x01\x02"), "");
  EXPECT_EQ(refusal("not an off file"), "");
}

}  // namespace
}  // namespace glissade
