# The whole algorithm: the limitations (obstacle distances, joint limits, singularities, zones,
# braking) and the velocity filters, over the Eigen-only kinematics (kinematics/). Plain Eigen in,
# plain Eigen out: no Bullet, no SDL, no allocation in the tick. Installable on its own:
# find_package(glissade) gives glissade::controllers and glissade::kinematics.
add_subdirectory(kinematics)

add_library(glissade_controllers
  src/damped_inverse.cc
  src/filter_status.cc
  src/control_tick.cc
  src/geometry_distance.cc
  src/joint_velocity_solver.cc
  src/limitation.cc
  src/limitation_builder.cc
  src/nnls.cc
  src/orthogonal_complement.cc
  src/protection_zone.cc
  src/qp_filter.cc
  src/sliding_filter.cc
  src/stop_filter.cc
  src/velocity_filter.cc
  src/vsd_filter.cc)
add_library(glissade::controllers ALIAS glissade_controllers)
set_target_properties(glissade_controllers PROPERTIES EXPORT_NAME controllers)
target_include_directories(glissade_controllers PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(glissade_controllers PUBLIC glissade::kinematics Eigen3::Eigen)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS glissade_controllers glissade_kinematics EXPORT glissadeTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/glissade ${CMAKE_CURRENT_SOURCE_DIR}/kinematics/include/glissade
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT glissadeTargets NAMESPACE glissade::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/glissade)
configure_package_config_file(glissadeConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/glissadeConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/glissade)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/glissadeConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/glissadeConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/glissadeConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/glissade)
