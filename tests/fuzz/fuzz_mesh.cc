// libFuzzer target: the scan readers, meshes (PLY and OFF read by glissade, OBJ and STL by
// assimp) and point clouds (XYZ by CGAL, PLY by glissade). The first byte picks the format; the
// rest is the file.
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
