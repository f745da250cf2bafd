// The PLY header check and body walk behind glissade's PLY reader.
#include "glissade/io/ply_header.h"

#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "engine/file_check.h"
#include "glissade/io/input_error.h"
#include "glissade/io/mesh_file.h"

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
  EXPECT_TRUE(header.elements[1].properties[0].is_list);
  EXPECT_EQ(header.elements[1].properties[0].count_type, PlyType::kUInt8);
  EXPECT_EQ(header.elements[1].properties[0].type, PlyType::kInt32);
  EXPECT_EQ(header.body_offset, static_cast<std::int64_t>(kTriangleHeader.size()));
  // and the mesh reader reads it
  EXPECT_EQ(readMeshFile(path, false).triangles.size(), 1u);
}

TEST(PlyHeader, AcceptsABinaryFileWhoseBodyHoldsItsElements) {
  const std::string header_crlf = "ply\r\nformat binary_little_endian 1.0\r\nelement vertex 2\r\n"
                                  "property double x\r\nproperty uint8 flag\r\nend_header\r\n";
  const std::string body(2 * (8 + 1), '\0');
  const PlyHeader header = checkPlyFile(writeTempFile("binary.ply", header_crlf + body));
  EXPECT_EQ(header.format, PlyHeader::Format::kBinaryLittleEndian);
  EXPECT_EQ(header.elements[0].properties[0].type, PlyType::kFloat64);
  EXPECT_EQ(plyTypeBytes(header.elements[0].properties[0].type), 8);
  EXPECT_EQ(plyTypeBytes(header.elements[0].properties[1].type), 1);
  EXPECT_EQ(header.body_offset, static_cast<std::int64_t>(header_crlf.size()));
  // a binary body that starts with the byte 10 right after "end_header\n" is read from that byte
  // (assimp 5.2 skipped it and read the body one byte late): the first x is 1.0 with its low
  // byte 10, 1.0 + 10 ulp
  const std::string header_lf = "ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty double x\n"
                                "property double y\nproperty double z\nend_header\n";
  std::string body_from_10(2 * 3 * 8, '\0');
  const double one = 1.0, two = 2.0;
  std::memcpy(&body_from_10[0], &one, 8);
  std::memcpy(&body_from_10[24], &two, 8);
  body_from_10[0] = '\n';  // the low byte of 1.0 is 0; now 1.0 + 10 ulp
  const std::vector<Eigen::Vector3d> points =
      readMeshFile(writeTempFile("from_10.ply", header_lf + body_from_10), true).vertices;
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0].x(), 1.0 + 10 * std::numeric_limits<double>::epsilon());
  EXPECT_EQ(points[1].x(), 2.0);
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
  EXPECT_NE(message.find(":11: body: (end of file): expected a line for each of the elements the header "
                         "declares (3 vertex); vertex 2 is missing"),
            std::string::npos)
      << message;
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
  std::string message = refusal(kTriangleHeader + vertices + "200 0 1 2\n");
  EXPECT_NE(message.find(":14: face 1 vertex_indices count: 200: expected a list count >= 0 that the values "
                         "after it on its line cover (3 values follow it)"),
            std::string::npos)
      << message;
  // a count is read on its line only, as assimp reads it
  message = refusal(kTriangleHeader + vertices + "3 0 1\n2\n");
  EXPECT_NE(message.find(":14: face 1 vertex_indices count: 3: expected a list count"), std::string::npos) << message;
  message = refusal(kTriangleHeader + vertices + "-1 0 1 2\n");
  EXPECT_NE(message.find("face 1 vertex_indices count: -1: expected an unsigned integer (digits only) in [0, 255]"),
            std::string::npos)
      << message;
  // a signed count type: in range, but negative
  std::string signed_count = kTriangleHeader;
  signed_count.replace(signed_count.find("list uchar"), 10, "list int");
  message = refusal(signed_count + vertices + "-1 0 1 2\n");
  EXPECT_NE(message.find("face 1 vertex_indices count: -1: expected a list count >= 0"), std::string::npos) << message;
  EXPECT_EQ(refusal(signed_count + vertices + "+3 0 1 2\n"), "");
  // assimp stops reading a number inside an integer part past 64 bits and takes the rest of its
  // digits as the next value (tests/fuzz/regressions/mesh/ply-vertex-with-a-21-digit-number)
  message = refusal(kTriangleHeader + "099999999999999999999 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_NE(message.find(":11: vertex 1 x: 099999999999999999999: expected a decimal number"), std::string::npos)
      << message;
  EXPECT_EQ(refusal(kTriangleHeader + "-123456789012345678.25 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), "");
  // binary: an unsigned 4-byte count of 2^32 - 1 after a float
  std::string binary = "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\n"
                       "element face 1\nproperty list uint int vertex_indices\nend_header\n";
  binary += std::string(4, '\0') + std::string(4, '\xff') + std::string(12, '\0');
  message = refusal(binary);
  EXPECT_NE(message.find("face 1 vertex_indices count: 4294967295: expected a list count that the values "
                         "after it cover (the file has 16 bytes from the count on)"),
            std::string::npos)
      << message;
  // the same file with a count of 3 is read
  binary.replace(binary.size() - 16, 4, std::string("\x03\0\0\0", 4));
  EXPECT_EQ(refusal(binary), "");
  // a signed count type's negative count (a count of billions, read as unsigned): char -1, 255
  // values after it
  std::string signed_binary = "ply\nformat binary_little_endian 1.0\nelement face 1\n"
                              "property list char uchar vertex_indices\nend_header\n";
  signed_binary += "\xff" + std::string(255, '\0');
  message = refusal(signed_binary);
  EXPECT_NE(message.find("face 1 vertex_indices count: -1: expected a list count >= 0"), std::string::npos) << message;
  signed_binary.replace(signed_binary.size() - 256, 1, "\x7f");
  EXPECT_EQ(refusal(signed_binary), "");
}

TEST(PlyHeader, ReadsEachAsciiValueAsANumberOfItsType) {
  // a word among a face list's numbers: assimp's reader does not move past it, and read later
  // values as list counts of billions (fuzz_mesh: tests/fuzz/regressions/mesh/ply-word-among-a-face-list)
  const std::string vertices = "0 0 0\n1 0 0\n0 1 0\n";
  std::string message = refusal(kTriangleHeader + vertices + "3 rty0 1 0\n");
  EXPECT_NE(message.find(":14: face 1 vertex_indices 1: rty0: expected an integer in [-2147483648, 2147483647]"),
            std::string::npos)
      << message;
  // a float property: decimal numbers as written, as assimp's fast_atof and an istream read alike
  auto vertex_x = [&](const std::string& x) { return refusal(kTriangleHeader + x + " 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"); };
  for (const char* x : {"1", "-1.5", "+.5", "1.", "1.e3", "2E-7", "007", "-0", "1e+018"}) {
    EXPECT_EQ(vertex_x(x), "") << x;
  }
  for (const char* x : {"nan", "inf", "1e", "1,5", "0x10", "1..2", "--1", ".", "-", "e5", "1e1234567890123456789",
                        "1.5f", "1\f2", "1\r2"}) {
    message = vertex_x(x);
    EXPECT_NE(message.find(":11: vertex 1 x: "), std::string::npos) << x << ": " << message;
    EXPECT_NE(message.find("expected a decimal number"), std::string::npos) << x << ": " << message;
  }
  // integer properties: integers in their type's range, without a sign where unsigned
  auto face = [&](const std::string& count_type, const std::string& count, const std::string& index) {
    std::string header = kTriangleHeader;
    header.replace(header.find("list uchar int"), 14, "list " + count_type + " int");
    return refusal(header + vertices + count + " 0 1 " + index + "\n");
  };
  EXPECT_EQ(face("uchar", "3", "2"), "");
  EXPECT_EQ(face("uint", "003", "+2"), "");
  EXPECT_NE(face("uchar", "3", "2.0").find("face 1 vertex_indices 3: 2.0: expected an integer"), std::string::npos);
  EXPECT_NE(face("int", "3", "2147483648").find("vertex_indices 3: 2147483648: expected an integer in"),
            std::string::npos);
  EXPECT_NE(face("uchar", "256", "2").find("count: 256: expected an unsigned integer (digits only) in [0, 255]"),
            std::string::npos);
  EXPECT_NE(face("ushort", "+3", "2").find("count: +3: expected an unsigned integer"), std::string::npos);
  EXPECT_NE(face("uchar", "3", "-2147483649").find("3: -2147483649: expected an integer in [-2147483648, 2147483647]"),
            std::string::npos);
  EXPECT_NE(face("short", "-1", "2").find("count: -1: expected a list count >= 0"), std::string::npos);
  EXPECT_NE(face("short", "32768", "2").find("count: 32768: expected an integer in [-32768, 32767]"),
            std::string::npos);
}

TEST(PlyHeader, ReadsEachAsciiElementAloneOnItsLine) {
  // assimp reads one element per line and drops what follows its last property, while CGAL and
  // an istream read across lines: so each element must fill its line exactly
  std::string message = refusal(kTriangleHeader + "0 0 0 7\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_NE(message.find(":11: vertex 1: 7: expected the element alone on its line"), std::string::npos) << message;
  message = refusal(kTriangleHeader + "0 0\n0 1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_NE(message.find(":11: vertex 1 z: 0 0: expected a value for each of the element's properties"),
            std::string::npos)
      << message;
  message = refusal(kTriangleHeader + "0 0 0\n\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_NE(message.find(":12: vertex 2 x: (empty line): expected a value"), std::string::npos) << message;
  // spaces and tabs around values, \r\n endings and lines past the last element are fine
  EXPECT_EQ(refusal(kTriangleHeader + "  0\t0 0 \r\n1 0 0\r\n0 1 0\r\n3 0 1 2\r\n\nanything\n"), "");
}

TEST(PlyHeader, RefusesControlCharactersAndEmptyElementsAndReadsOtherElementsInAnyOrder) {
  const std::string start = "ply\nformat ascii 1.0\n";
  const std::string elements = "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                               "element face 1\nproperty list uchar int vertex_indices\n";
  const std::string body = "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  // a form feed ends a line for some readers (assimp 5.2) and not for others
  std::string message = refusal(start + "comment \felement vertex 9\n" + elements + body);
  EXPECT_NE(message.find(":3: header line: comment \felement vertex 9: expected printable"), std::string::npos)
      << message;
  message = refusal(start + "element empty 2\n" + elements + body);
  EXPECT_NE(message.find(":3: element: element empty 2: expected properties for an element with items"),
            std::string::npos)
      << message;
  // what the format allows and some readers misread, read as the format has it: an element before
  // the vertices (a MeshLab camera; assimp 5.2 read it as empty and its data as the first vertex),
  // an element name starting with a digit (assimp 5.2 read the digits as its count), a comment or
  // obj_info among an element's properties (assimp 5.2 dropped the properties after it)
  const std::string camera = start + "element camera 1\nproperty float f\nelement 6ace 0\nproperty float g\n" +
                             "element vertex 3\nproperty float x\ncomment between\nproperty float y\nobj_info z\n" +
                             "property float z\nelement face 1\nproperty list uchar int vertex_indices\n" +
                             "end_header\n0.5\n0 0 1\n1 0 1\n0 1 1\n3 0 1 2\n";
  const TriangleSoup read = readMeshFile(writeTempFile("camera.ply", camera), false);
  ASSERT_EQ(read.vertices.size(), 3u);
  EXPECT_EQ(read.vertices[0], Eigen::Vector3d(0, 0, 1));
  EXPECT_EQ(read.vertices[1], Eigen::Vector3d(1, 0, 1));
  EXPECT_EQ(read.vertices[2], Eigen::Vector3d(0, 1, 1));
  ASSERT_EQ(read.triangles.size(), 1u);
  // and comments and obj_info between elements (also ones that start with a number or an
  // element's name), other elements after the faces
  const std::string accepted = start + "obj_info scanner 2\ncomment 3 scans merged\ncomment vertex 12\n" +
                               "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                               "comment 7 of them\nobj_info x\nelement face 1\nproperty list uchar int vertex_indices\n"
                               "element camera 1\nproperty float f\n" +
                               "end_header\n0 0 1\n1 0 1\n0 1 1\n3 0 1 2\n0.5\n";
  EXPECT_EQ(refusal(accepted), "");
  const TriangleSoup mesh = readMeshFile(writeTempFile("accepted.ply", accepted), false);
  ASSERT_EQ(mesh.triangles.size(), 1u);
  ASSERT_EQ(mesh.vertices.size(), 3u);
  EXPECT_EQ(mesh.vertices[0].z(), 1.0);
}

}  // namespace
}  // namespace glissade
