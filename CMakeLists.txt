cmake_minimum_required(VERSION 3.22)
project(glissade VERSION 0.1.0 LANGUAGES C CXX)

# Boost through its own BoostConfig.cmake (Debian ships it): CMake 3.30 removed FindBoost
if(POLICY CMP0167)
  cmake_policy(SET CMP0167 NEW)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(GLISSADE_BUILD_TESTS "Build the test suite" ON)
option(GLISSADE_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(GLISSADE_FUZZ "Build the libFuzzer targets (clang, with the fuzz preset's sanitizers)" OFF)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# Every target compiles as a unity build (CMake joins up to 8 sources of a target into one
# translation unit): the Eigen, Bullet and CGAL headers and their templates are then parsed and
# instantiated once per batch instead of once per source, about a third of a fresh build. So two
# sources of one target cannot both define a helper of the same name in their anonymous
# namespaces: share it (tests/test_directory.h, tests/controllers/qp_problems.h) or name it
# after its file. -DGLISSADE_UNITY_BUILD=OFF for an edit-compile loop of one source at a time.
option(GLISSADE_UNITY_BUILD "Compile every target as a unity build" ON)
set(CMAKE_UNITY_BUILD ${GLISSADE_UNITY_BUILD})

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# controllers/ (with the Eigen-only kinematics it needs) is an installable package of its own.
add_subdirectory(controllers)
add_subdirectory(engine)
add_subdirectory(app)

if(GLISSADE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GLISSADE_BUILD_BENCHMARKS)
  add_subdirectory(tests/benchmarks)
endif()
if(GLISSADE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GLISSADE_FUZZ: libFuzzer needs clang (the fuzz preset sets it)")
  endif()
  add_subdirectory(tests/fuzz)
endif()
