# engine/: everything between the files a user gives and the control tick, in five layers, each
# a library that includes only the layers before it (and glissade::controllers):
#   io        file formats and the bad-input error (YAML, CSV, meshes)
#   geometry  the Bullet world with exact signed distances, convex parts, the arm's capsules
#   scan      point clouds and scans turned into convex obstacles, and their cache
#   scene     robot descriptions (YAML, URDF) and scenes
#   sim       the physics, the tick with the Bullet world, the synthetic operator
# glissade::engine is all five. tests/layering_test.py checks the includes.
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
find_package(yaml-cpp REQUIRED)
find_package(urdfdom REQUIRED)
# urdf_robot.cc captures urdfdom's console output through console_bridge, which urdfdom 4 (Debian
# 13) no longer passes on to its users' link line: linked by name
pkg_check_modules(CONSOLE_BRIDGE REQUIRED IMPORTED_TARGET console_bridge)
# MuJoCo's compiler for MJCF robots. Not find_package(mujoco): Debian's mujocoConfig.cmake names
# /usr/include/libqhull_r/, which libmujoco-dev does not pull in (Debian 12 and 13)
find_library(MUJOCO_LIBRARY NAMES mujoco REQUIRED)
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
add_library(glissade_mujoco INTERFACE)
target_link_libraries(glissade_mujoco INTERFACE ${MUJOCO_LIBRARY})
target_include_directories(glissade_mujoco SYSTEM INTERFACE ${MUJOCO_INCLUDE_DIR})
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
find_package(CGAL REQUIRED)
find_library(HACD_LIBRARY NAMES HACD-float64 REQUIRED)

# glissade_engine_layer(NAME SOURCES src... PUBLIC lib... PRIVATE lib...): engine/NAME as the
# library glissade_NAME (alias glissade::NAME), its public headers in NAME/include/glissade/NAME/.
function(glissade_engine_layer name)
  cmake_parse_arguments(L "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  list(TRANSFORM L_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/${name}/src/)
  add_library(glissade_${name} ${L_SOURCES})
  add_library(glissade::${name} ALIAS glissade_${name})
  target_include_directories(glissade_${name}
    PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/${name}/include
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/${name}/src)
  target_link_libraries(glissade_${name} PUBLIC ${L_PUBLIC} PRIVATE ${L_PRIVATE})
endfunction()

glissade_engine_layer(io
  SOURCES command_script.cc csv_row.cc input_error.cc mesh_file.cc off_mesh.cc ply_header.cc
          ply_mesh.cc stl_mesh.cc triangle_soup.cc weld_vertices.cc yaml_reader.cc
  PUBLIC glissade::kinematics yaml-cpp
  PRIVATE PkgConfig::ASSIMP)

# Bullet stays out of app/: only geometry and sim link it (bullet_shapes.h is for sim)
glissade_engine_layer(geometry
  SOURCES bullet_hull.cc bullet_shapes.cc collision_points.cc collision_world.cc
          convex_decomposition.cc cylinder_distance.cc enclosing_capsule.cc epa.cc flat_region_split.cc gjk.cc
          penetration_probe.cc planar_regions.cc signed_distance.cc simplex.cc triangle_mesh.cc
  PUBLIC glissade::controllers glissade::io
  PRIVATE PkgConfig::BULLET CGAL::CGAL ${HACD_LIBRARY})

glissade_engine_layer(scan
  SOURCES obstacle_limits.cc point_cloud.cc scan_cache.cc scan_pipeline.cc
  PUBLIC glissade::geometry
  PRIVATE CGAL::CGAL PkgConfig::XXHASH)

glissade_engine_layer(scene
  SOURCES chain_parts.cc mesh_capsules_cache.cc mjcf_robot.cc robot_file.cc scene.cc scene_scans.cc
          urdf_robot.cc
  PUBLIC glissade::scan
  PRIVATE urdfdom::urdfdom_model PkgConfig::CONSOLE_BRIDGE glissade_mujoco PkgConfig::XXHASH)
target_compile_definitions(glissade_scene PRIVATE
  GLISSADE_SOURCE_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")

glissade_engine_layer(sim
  SOURCES human_operator.cc human_operator_parameters.cc operator_kind.cc physics_world.cc simulation.cc
    synthetic_operator.cc teleop_controller.cc
  PUBLIC glissade::scene
  PRIVATE PkgConfig::BULLET)

add_library(glissade_engine INTERFACE)
add_library(glissade::engine ALIAS glissade_engine)
target_link_libraries(glissade_engine INTERFACE glissade::sim)
