// Real scans for the tests, from Debian's libcgal-demo (/usr/share/doc/libcgal-dev/data.tar.gz):
// the Stanford bunny mesh, the kitten and hippo point clouds. No one here made them.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include <unistd.h>

namespace glissade::testing {

// Extracts `member` (e.g. "data/points_3/kitten.xyz") into a temporary directory of this test
// process (ctest runs tests in parallel: none reads a file another is extracting) and returns its
// path; fails the test (and returns "") when the archive is missing.
inline std::string cgalDataFile(const std::string& member) {
  const std::string dir = ::testing::TempDir() + "/glissade_cgal_data_" + std::to_string(::getpid());
  const std::string command = "mkdir -p '" + dir +
                              "' && tar xzf /usr/share/doc/libcgal-dev/data.tar.gz -C '" + dir +
                              "' '" + member + "'";
  if (std::system(command.c_str()) != 0) {
    ADD_FAILURE() << "cannot extract " << member
                  << " from libcgal-demo's data.tar.gz (apt-get install libcgal-demo)";
    return "";
  }
  return dir + "/" + member;
}

}  // namespace glissade::testing
