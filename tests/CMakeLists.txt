# The test suite. The sources mirror the tree (tests/controllers/ for controllers/, tests/engine/
# for engine/, tests/app/... for app/...); they are built into one executable per layer, so that
# a fresh build links three test programs instead of one per source. ctest still knows every test
# by its own name (Suite.Test) and runs each as a process of its own.
find_package(GTest REQUIRED)
include(GoogleTest)
find_package(nlohmann_json REQUIRED)

# glissade_test_program(NAME SOURCES src... LIBS lib... [PCH_FROM program]): a GoogleTest
# executable whose tests are registered with ctest one by one. Each links allocation_counter.cc
# (allocation_counter.h), and parses GoogleTest, Eigen and the standard library once, from a
# precompiled header of its own or, with PCH_FROM, of a program built with the same flags.
function(glissade_test_program name)
  cmake_parse_arguments(T "" "PCH_FROM" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/allocation_counter.cc)
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    GLISSADE_TEST_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets"
    GLISSADE_BINARY="$<TARGET_FILE:glissade>")
  if(T_PCH_FROM)
    target_precompile_headers(${name} REUSE_FROM ${T_PCH_FROM})
  else()
    target_precompile_headers(${name} PRIVATE
      <gtest/gtest.h> <Eigen/Dense> <Eigen/Geometry>
      <algorithm> <array> <cmath> <cstdint> <filesystem> <fstream> <functional> <map> <memory>
      <random> <set> <sstream> <string> <vector>)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

# controllers/ and the Eigen-only kinematics, and the tick's allocations (no_allocation_test.cc:
# none, counted as operator new and malloc calls)
file(GLOB controller_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/controllers/*_test.cc)
glissade_test_program(controllers_tests SOURCES ${controller_tests}
  LIBS glissade::controllers glissade::engine)

# engine/, a folder per layer (io, geometry, scan, scene, sim)
file(GLOB engine_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/engine/*/*_test.cc)
glissade_test_program(engine_tests SOURCES ${engine_tests} LIBS glissade::engine PCH_FROM controllers_tests)
# the geometry layer's private algorithms (GJK, EPA, closed forms) are tested directly, with
# the Bullet flags their headers need (double precision)
target_include_directories(engine_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/engine
                           ${PROJECT_SOURCE_DIR}/engine/geometry/src)
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
target_link_libraries(engine_tests PRIVATE PkgConfig::BULLET)
# the MJCF reader's tests compare with MuJoCo's own kinematics
target_link_libraries(engine_tests PRIVATE glissade_mujoco)

# app/ (its own precompiled header: SDL's flags define _REENTRANT): the commands (through their functions, or by running the glissade binary they need
# built), the input, the renderer and the GUI's pieces (headless EGL or OSMesa, and SDL's virtual
# joystick, need no display), the user studies (protocols, condition orders, the trial's
# measures, the Stroop task), their record (schema, batches, a writer killed with SIGKILL, CSV
# export), their analysis (the statistics compared case by case with scipy, Debian's
# python3-scipy; the report; the SVG charts) and the adversarial safety sweep
file(GLOB app_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*/*_test.cc)
glissade_test_program(app_tests SOURCES ${app_tests}
  LIBS glissade_app_commands glissade_app_input glissade_analysis glissade_study_analysis glissade_study
       glissade_study_record glissade_stress nlohmann_json::nlohmann_json)
target_compile_definitions(app_tests PRIVATE
  GLISSADE_SCIPY_REFERENCE="${CMAKE_CURRENT_SOURCE_DIR}/app/analysis/scipy_reference.py")
add_dependencies(app_tests glissade)  # the binary the command tests run

add_subdirectory(extra)

# the controllers package, installed and used from a project of its own: the README's 1 kHz
# example, then the same loop tick for tick over trials of the simulator's tick (record_trial)
add_executable(record_trial package/record_trial.cc)
target_link_libraries(record_trial PRIVATE glissade::engine)
target_include_directories(record_trial PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/package)
add_test(NAME controllers_package_find_package
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package/run_package_test.sh ${PROJECT_BINARY_DIR}
          $<TARGET_FILE:record_trial> "${CMAKE_EXE_LINKER_FLAGS}")
set_tests_properties(controllers_package_find_package PROPERTIES TIMEOUT 300)

find_package(Python3 REQUIRED COMPONENTS Interpreter)
# the layers' include arrows point one way (README.md, "Layout")
add_test(NAME layering_test
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/layering_test.py)

# the set-up scripts: deb-src entries derived from sample apt configurations (scripts/)
add_test(NAME deb_src_entries_test
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/scripts/deb_src_entries_test.py)

# A real single-node Slurm (munge, slurmctld, slurmd on localhost) running the job-array scripts
# of scripts/slurm/, their merged results against unsharded runs. Root only, and not in the
# default suite: `ctest --preset slurm`.
add_test(NAME slurm_shards_test
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_shards_test.sh $<TARGET_FILE:glissade> ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm_shards_test PROPERTIES LABELS slurm TIMEOUT 900 RUN_SERIAL ON)

# A seed gives the same draws on every standard library: the draws of one synthetic run
# (tests/portable_seeds/draws.cc) built with g++ and libstdc++ and with clang++ and libc++
# (Debian's clang, libc++-dev, libc++abi-dev; fails without them), compared byte for byte
add_test(NAME portable_seeds_test
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/portable_seeds/portable_seeds_test.sh ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/portable_seeds)
set_tests_properties(portable_seeds_test PROPERTIES TIMEOUT 300)
