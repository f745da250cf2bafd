# Tests with special builds (see each entry).

# qp_alglib_test: QpFilter cross-checked against ALGLIB's QP solver. ALGLIB (Debian
# libalglib-dev, installed by scripts/install-deps) is linked into this test only.
find_library(GLISSADE_ALGLIB_LIBRARY NAMES alglib)
find_path(GLISSADE_ALGLIB_INCLUDE_DIR optimization.h PATH_SUFFIXES libalglib alglib)
if(GLISSADE_ALGLIB_LIBRARY AND GLISSADE_ALGLIB_INCLUDE_DIR)
  add_executable(qp_alglib_test qp_alglib_test.cc)
  target_include_directories(qp_alglib_test SYSTEM PRIVATE ${GLISSADE_ALGLIB_INCLUDE_DIR})
  target_include_directories(qp_alglib_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(qp_alglib_test PRIVATE glissade::controllers ${GLISSADE_ALGLIB_LIBRARY}
    GTest::gtest GTest::gtest_main)
  gtest_discover_tests(qp_alglib_test TEST_PREFIX "qp_alglib_test." DISCOVERY_TIMEOUT 60)
else()
  message(FATAL_ERROR "ALGLIB not found: install libalglib-dev (scripts/install-deps does)")
endif()

# no_allocation_test: the controllers' tick under EIGEN_RUNTIME_NO_MALLOC. The
# controller sources are compiled into the test itself (the library is built without the
# check), with assertions on, so any Eigen heap allocation in the tested window aborts.
file(GLOB glissade_controller_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/controllers/src/*.cc)
add_executable(no_allocation_test no_allocation_test.cc ${glissade_controller_sources}
  ${PROJECT_SOURCE_DIR}/engine/kinematics/src/kinematics.cc)
target_include_directories(no_allocation_test PRIVATE
  ${PROJECT_SOURCE_DIR}/controllers/include ${PROJECT_SOURCE_DIR}/engine/kinematics/include
  ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(no_allocation_test PRIVATE EIGEN_RUNTIME_NO_MALLOC)
target_compile_options(no_allocation_test PRIVATE -UNDEBUG)
target_link_libraries(no_allocation_test PRIVATE Eigen3::Eigen GTest::gtest GTest::gtest_main)
gtest_discover_tests(no_allocation_test TEST_PREFIX "no_allocation_test." DISCOVERY_TIMEOUT 60)
