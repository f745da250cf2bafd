// The PLY header check that guards assimp's and CGAL's PLY readers.
#include "glissade/engine/ply_header.h"

#include <gtest/gtest.h>

#include <string>

#include "engine/file_check.h"
#include "glissade/engine/input_error.h"
#include "glissade/engine/mesh_file.h"

namespace glissade {
namespace {

const std::string kTriangleHeader =
    "ply\nformat ascii 1.0\ncomment a triangle\nelement vertex 3\nproperty float x\n"
    "property float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\n"
    "end_header\n";

using testing::writeTempFile;

// The message of the InputError that checkPlyFile throws, or "" when it throws none
std::string refusal(const std::string& bytes) {
  return testing::refusalOf([](const std::string& path) { checkPlyFile(path); }, "ply_header_test.ply", bytes);
}

TEST(PlyHeader, ReadsTheElementsOfAValidAsciiFile) {
  const std::string path = writeTempFile("triangle.ply", kTriangleHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  const PlyHeader header = checkPlyFile(path);
  EXPECT_EQ(header.format, PlyHeader::Format::kAscii);
  ASSERT_EQ(header.elements.size(), 2u);
  EXPECT_EQ(header.elements[0].name, "vertex");
  EXPECT_EQ(header.elements[0].count, 3);
  ASSERT_EQ(header.elements[0].properties.size(), 3u);
  EXPECT_EQ(header.elements[1].properties[0].count_bytes, 1);
  EXPECT_EQ(header.elements[1].properties[0].value_bytes, 4);
  EXPECT_EQ(header.body_offset, static_cast<std::int64_t>(kTriangleHeader.size()));
  // and the reader behind the check still reads it
  EXPECT_EQ(readMeshFile(path, false).triangles.size(), 1u);
}

TEST(PlyHeader, AcceptsABinaryFileWhoseBodyHoldsItsElements) {
  std::string bytes = "ply\r\nformat binary_little_endian 1.0\r\nelement vertex 2\r\nproperty double x\r\n"
                      "property uint8 flag\r\nend_header\r\n";
  bytes += std::string(2 * (8 + 1), '\0');
  const PlyHeader header = checkPlyFile(writeTempFile("binary.ply", bytes));
  EXPECT_EQ(header.format, PlyHeader::Format::kBinaryLittleEndian);
  EXPECT_EQ(header.elements[0].properties[0].value_bytes, 8);
}

TEST(PlyHeader, RefusesAFileWithoutEndHeaderWhichAssimpLoopsOn) {
  // the fuzzer's hang (tests/fuzz/regressions/mesh/ply-without-end-header), in short
  const std::string message = refusal("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n0 0 0\n");
  EXPECT_NE(message.find("ply_header_test.ply:5"), std::string::npos) << message;
  EXPECT_NE(message.find("end_header"), std::string::npos) << message;
}

TEST(PlyHeader, RefusesEachMalformedHeaderLineNamingItsLine) {
  struct Case {
    std::string bytes;
    std::string line_and_text;
  };
  const Case cases[] = {
      {"plx\nformat ascii 1.0\nend_header\n", ":1: magic: plx"},
      {"ply\nformat ascii 2.0\nend_header\n", ":2: format: format ascii 2.0"},
      {"ply\nformat ascii 1.0\nelement vertex -1\nend_header\n", ":3: element: element vertex -1"},
      {"ply\nformat ascii 1.0\nelement vertex 3x\nend_header\n", ":3: element: element vertex 3x"},
      {"ply\nformat ascii 1.0\nproperty float x\nend_header\n", ":3: property: property float x"},
      {"ply\nformat ascii 1.0\nelement vertex 0\nproperty floattex x\nend_header\n",
       ":4: property: property floattex x"},
      {"ply\nformat ascii 1.0\nelement face 0\nproperty list float int idx\nend_header\n",
       ":4: property: property list float int idx"},
      {"ply\nformat ascii 1.0\nelement vertex 0\nelement vertex 0\nend_header\n",
       ":4: element: element vertex 0"},
      {"ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float x\nend_header\n",
       ":5: property: property float x"},
      {"ply\nformat ascii 1.0\nproperty0 1 0\nend_header\n", ":3: header line: property0 1 0"},
      {"ply\nelement vertex 0\nend_header\n", ":2: element: element vertex 0"},
  };
  for (const Case& c : cases) {
    const std::string message = refusal(c.bytes);
    EXPECT_NE(message.find("ply_header_test.ply" + c.line_and_text), std::string::npos)
        << "expected \"" << c.line_and_text << "\" in: " << message;
    EXPECT_NE(message.find("expected"), std::string::npos) << message;
  }
}

TEST(PlyHeader, RefusesABodyShorterThanTheElementsDeclared) {
  // ASCII: 3 vertices of 3 values need 9 values; 3 are there
  std::string message = refusal(kTriangleHeader + "0 0 0\n");
  EXPECT_NE(message.find(":11: body: 3 values"), std::string::npos) << message;
  EXPECT_NE(message.find("at least 9 values after end_header for the elements the header declares (3 vertex)"), std::string::npos) << message;
  // binary: two doubles need 16 bytes; 15 are there
  message = refusal("ply\nformat binary_big_endian 1.0\nelement vertex 2\nproperty double x\nend_header\n" +
                    std::string(15, '\0'));
  EXPECT_NE(message.find("body: 15 bytes"), std::string::npos) << message;
  EXPECT_NE(message.find("at least 16 bytes"), std::string::npos) << message;
}

TEST(PlyHeader, RefusesAListCountTheFileCannotCover) {
  // assimp allocates a list's count before reading its values: a count of billions in a file of
  // a few bytes was an 11 GB allocation (tests/fuzz/regressions/mesh/ply-list-count-past-the-file)
  const std::string vertices = "0 0 0\n1 0 0\n0 1 0\n";
  std::string message = refusal(kTriangleHeader + vertices + "30211 0 1 2\n");
  EXPECT_NE(message.find(":14: face 1 vertex_indices count: 30211: expected a list count that the values "
                         "after it cover (the file has 4 values from the count on)"),
            std::string::npos)
      << message;
  message = refusal(kTriangleHeader + vertices + "-1 0 1 2\n");
  EXPECT_NE(message.find("face 1 vertex_indices count: -1: expected a list count >= 0"), std::string::npos) << message;
  // assimp stops reading a number inside an integer part past 64 bits and takes the rest of its
  // digits as the next value (tests/fuzz/regressions/mesh/ply-vertex-with-a-21-digit-number)
  message = refusal(kTriangleHeader + "099999999999999999999 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_NE(message.find(":11: value: 099999999999999999999: expected a number of at most 18 digits before "
                         "its decimal point"),
            std::string::npos)
      << message;
  EXPECT_EQ(refusal(kTriangleHeader + "-123456789012345678.25 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), "");
  // binary: a 4-byte count of 2^32 - 1 after 3 floats
  std::string binary = "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\n"
                       "element face 1\nproperty list int int vertex_indices\nend_header\n";
  binary += std::string(4, '\0') + std::string(4, '\xff') + std::string(12, '\0');
  message = refusal(binary);
  EXPECT_NE(message.find("face 1 vertex_indices count: 4294967295: expected a list count that the values "
                         "after it cover (the file has 16 bytes from the count on)"),
            std::string::npos)
      << message;
  // the same file with a count of 3 is read
  binary.replace(binary.size() - 16, 4, std::string("\x03\0\0\0", 4));
  EXPECT_EQ(refusal(binary), "");
}

}  // namespace
}  // namespace glissade
