// libFuzzer target: the scan readers, meshes (PLY, OFF and STL, binary and ASCII, read by
// glissade; OBJ by assimp; every mesh then welded) and point clouds (XYZ by CGAL, PLY by
// glissade). The first byte picks the format; the rest is the file. The STL seeds (binary and
// ASCII, a binary header beginning with "solid", a count that wraps a 32-bit size, a truncated
// file) are in regressions/mesh/, which scripts/fuzz copies into the corpus.
#include "fuzz_input.h"
#include "glissade/io/mesh_file.h"
#include "glissade/scan/point_cloud.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const char* const kNames[] = {"scan.ply", "scan.obj", "scan.stl", "scan.off", "cloud.xyz", "cloud.ply"};
  const int kind = data[0] % 6;
  const std::string path = glissade::fuzz::writeInput(data + 1, size - 1, kNames[kind]);
  glissade::fuzz::refuseOrRead([&] {
    if (kind >= 4) {
      glissade::readPointCloudFile(path);
    } else {
      glissade::readMeshFile(path, true);
    }
  });
  return 0;
}
