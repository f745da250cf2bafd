# Tests with special builds.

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
