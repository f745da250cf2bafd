# Eigen-only kinematics of serial arms: shipped with glissade::controllers.
add_library(glissade_kinematics src/kinematics.cc)
add_library(glissade::kinematics ALIAS glissade_kinematics)
set_target_properties(glissade_kinematics PROPERTIES EXPORT_NAME kinematics)
target_include_directories(glissade_kinematics PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(glissade_kinematics PUBLIC Eigen3::Eigen)
target_compile_features(glissade_kinematics PUBLIC cxx_std_20)
