# engine/: robot files, the Bullet world, limitations and the control tick.
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
find_package(yaml-cpp REQUIRED)
find_package(urdfdom REQUIRED)
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)

add_library(glissade_engine
  src/bullet_hull.cc
  src/bullet_shapes.cc
  src/collision_world.cc
  src/collision_points.cc
  src/command_script.cc
  src/convex_decomposition.cc
  src/csv_row.cc
  src/enclosing_capsule.cc
  src/input_error.cc
  src/limitation_builder.cc
  src/mesh_file.cc
  src/ply_mesh.cc
  src/off_mesh.cc
  src/physics_world.cc
  src/ply_header.cc
  src/point_cloud.cc
  src/protection_zone.cc
  src/robot_file.cc
  src/scan_cache.cc
  src/scan_pipeline.cc
  src/scene.cc
  src/signed_distance.cc
  src/simulation.cc
  src/synthetic_operator.cc
  src/teleop_controller.cc
  src/triangle_mesh.cc
  src/urdf_robot.cc
  src/yaml_reader.cc)
add_library(glissade::engine ALIAS glissade_engine)
target_include_directories(glissade_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# Bullet stays private: app/ never sees a Bullet header
target_link_libraries(glissade_engine
  PUBLIC glissade::controllers glissade::kinematics yaml-cpp
  PRIVATE PkgConfig::BULLET urdfdom::urdfdom_model)
target_compile_definitions(glissade_engine PRIVATE
  GLISSADE_SOURCE_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
# scans: assimp reads meshes, CGAL (header-only) reads clouds, drops outliers, reconstructs and
# decimates, Bullet's HACD splits, xxHash keys the scan cache
find_package(CGAL REQUIRED)
find_library(HACD_LIBRARY NAMES HACD-float64 REQUIRED)
target_link_libraries(glissade_engine PRIVATE CGAL::CGAL ${HACD_LIBRARY} PkgConfig::ASSIMP
                      PkgConfig::XXHASH)
