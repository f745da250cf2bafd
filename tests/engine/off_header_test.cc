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
  // the fuzzer's input: "OFF4 555...54.0" declares 4 vertices and, wrapped at 32 bits as assimp
  // wraps it, 3817748706 faces
  message = refusal("OFF4 " + std::string(80, '5') + "4.0");
  EXPECT_NE(message.find(":1: counts: 4 vertices, 3817748706 faces"), std::string::npos) << message;
  EXPECT_NE(message.find("at most 1e9"), std::string::npos) << message;
  // without the keyword assimp reads the first words as the counts, wrapped at 32 bits:
  // 5555555002153233344269 mod 2^32 is 3489195789
  message = refusal("5555555002153233344269\r0707\r0707\n");
  EXPECT_NE(message.find(":1: counts: 3489195789 vertices, 707 faces: expected at most 1e9"), std::string::npos)
      << message;
  // the fuzzer's input: a comment ended by \r alone, as assimp ends it, and not by \n (a 12 GB
  // allocation: tests/fuzz/regressions/mesh/off-counts-after-a-comment-ended-by-cr)
  message = refusal("555555500215323334426797\r#0\xaf" "00\r0707\xaf" "7");
  EXPECT_NE(message.find("vertices, 707 faces: expected at most 1e9"), std::string::npos) << message;
  // and a 4 starting a file without the keyword is the homogeneous prefix to assimp: "4 3 5" is
  // 3 vertices and 5 faces (and the first vertex's x its edge count), "45 1 1" 5 vertices and 1 face
  message = refusal("4 3 5\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_NE(message.find("3 vertices, 5 faces: expected counts the file can hold (it has 12 values after them, "
                         "14 needed)"),
            std::string::npos)
      << message;
  message = refusal("45 1 1\n0 0 0\n");
  EXPECT_NE(message.find("5 vertices, 1 faces"), std::string::npos) << message;
  message = refusal("3 4 6\n0 0 0\n1 0 0\n");
  EXPECT_NE(message.find("3 vertices, 4 faces: expected counts the file can hold (it has 6 values after them, "
                         "13 needed)"),
            std::string::npos)
      << message;
  // and a file without the keyword whose counts it can hold passes the check, and is read
  const std::string bare = writeTempFile("bare.off", "# a triangle\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(checkOffFile(bare).faces, 1);
  EXPECT_EQ(readMeshFile(bare, false).triangles.size(), 1u);
}

TEST(OffHeader, RefusesWhatAssimpWouldRefuseNamingTheLine) {
  std::string message = refusal("OFF BINARY\n\x01\x02");
  EXPECT_NE(message.find(":1: counts: 0 vertices, 0 faces: expected at least one vertex and one face"),
            std::string::npos)
      << message;
  message = refusal("# made by hand\nnot an off file");
  EXPECT_NE(message.find(":2: header: not: expected an OFF header"), std::string::npos) << message;
  message = refusal("nOFF 4\n3 1 0\n0 0 0 0\n3 0 0 0\n");
  EXPECT_NE(message.find(":1: dimension: 4: expected a vertex dimension of 1 to 3"), std::string::npos) << message;
  message = refusal(std::string("\xff\xfeO\0F\0F\0", 8));
  EXPECT_NE(message.find("UTF-16 or UTF-32 byte order mark"), std::string::npos) << message;
  message = refusal("");
  EXPECT_NE(message.find("(empty file)"), std::string::npos) << message;
  // what assimp reads: the prefixes, a UTF-8 byte order mark, a 2-D file with its dimension
  EXPECT_EQ(refusal("\xef\xbb\xbf" + kTetrahedron), "");
  EXPECT_EQ(refusal("NOFF\n1 1 0\n0 0 0 0 0 1\n1 0\n"), "");
  EXPECT_EQ(refusal("nOFF 2\n3 1 0\n0 0\n1 0\n0 1\n3 0 1 2\n"), "");
  const std::string path = writeTempFile("bom.off", "\xef\xbb\xbf" + kTetrahedron);
  EXPECT_EQ(readMeshFile(path, false).triangles.size(), 4u);
}

}  // namespace
}  // namespace glissade
