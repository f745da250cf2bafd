# The test suite: one executable per source file under test, mirroring the sources.
find_package(GTest REQUIRED)
include(GoogleTest)

# glissade_test(NAME SOURCE... LIBS lib...): a GoogleTest executable registered with ctest.
function(glissade_test name)
  cmake_parse_arguments(T "" "" "LIBS" ${ARGN})
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    GLISSADE_TEST_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets"
    GLISSADE_BINARY="$<TARGET_FILE:glissade>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

file(GLOB controller_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/controllers/*_test.cc)
foreach(src ${controller_tests})
  get_filename_component(name ${src} NAME_WE)
  glissade_test(${name} ${src} LIBS glissade::controllers glissade::engine)
endforeach()

file(GLOB engine_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/engine/*_test.cc)
foreach(src ${engine_tests})
  get_filename_component(name ${src} NAME_WE)
  glissade_test(${name} ${src} LIBS glissade::engine)
  # engine-internal headers without Bullet types (physics_world.h) are tested directly
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
endforeach()

# The command tests: those that only run the glissade binary link nothing of it (a link of the
# whole app per test is most of the suite's build time); the others link what they call.
find_package(nlohmann_json REQUIRED)
set(binary_only_tests bench_command_test cli_arguments_test gui_command_test render_command_test study_command_test
    study_gui_test)
file(GLOB app_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*_test.cc)
foreach(src ${app_tests})
  get_filename_component(name ${src} NAME_WE)
  if(name IN_LIST binary_only_tests)
    glissade_test(${name} ${src} LIBS nlohmann_json::nlohmann_json)
  elseif(name STREQUAL "scan_command_test")
    glissade_test(${name} ${src} LIBS glissade::engine nlohmann_json::nlohmann_json)
  else()
    glissade_test(${name} ${src} LIBS glissade_app_commands)
  endif()
  add_dependencies(${name} glissade)  # the binary they run
endforeach()

file(GLOB app_input_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/input/*_test.cc)
foreach(src ${app_input_tests})
  get_filename_component(name ${src} NAME_WE)
  glissade_test(${name} ${src} LIBS glissade_app_input)
endforeach()

# the renderer and the GUI's pieces (headless EGL or OSMesa, and SDL's virtual joystick, need no display)
file(GLOB app_view_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/render/*_test.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/app/gui/*_test.cc)
foreach(src ${app_view_tests})
  get_filename_component(name ${src} NAME_WE)
  glissade_test(${name} ${src} LIBS glissade_app_commands)
endforeach()

# the user-study statistics, compared case by case with scipy (Debian's python3-scipy)
glissade_test(statistics_test ${CMAKE_CURRENT_SOURCE_DIR}/app/analysis/statistics_test.cc
              LIBS glissade_analysis)
target_compile_definitions(statistics_test PRIVATE
  GLISSADE_SCIPY_REFERENCE="${CMAKE_CURRENT_SOURCE_DIR}/app/analysis/scipy_reference.py")

# the study report from a database built here (tables, tests, figures, stats.json, errors),
# with `glissade analyze`'s command function; and the SVG bar charts
glissade_test(study_report_test ${CMAKE_CURRENT_SOURCE_DIR}/app/analysis/study_report_test.cc
              LIBS glissade_app_commands)
glissade_test(svg_chart_test ${CMAKE_CURRENT_SOURCE_DIR}/app/analysis/svg_chart_test.cc
              LIBS glissade_study_analysis)

# the user studies: protocols (the shipped ones against the thesis), condition orders, the
# trial's measures, the Stroop task
file(GLOB study_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/study/*_test.cc)
foreach(src ${study_tests})
  get_filename_component(name ${src} NAME_WE)
  glissade_test(${name} ${src} LIBS glissade_study)
endforeach()

# the study record: schema, read-back, batches, a writer killed with SIGKILL, errors, CSV export
glissade_test(study_database_test ${CMAKE_CURRENT_SOURCE_DIR}/app/record/study_database_test.cc
              LIBS glissade_study_record)
glissade_test(csv_export_test ${CMAKE_CURRENT_SOURCE_DIR}/app/record/csv_export_test.cc
              LIBS glissade_study_record)

add_subdirectory(extra)

# the controllers package, installed and used from a project of its own
add_test(NAME controllers_package_find_package
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package/run_package_test.sh ${PROJECT_BINARY_DIR}
          "${CMAKE_EXE_LINKER_FLAGS}")
set_tests_properties(controllers_package_find_package PROPERTIES TIMEOUT 300)

# the adversarial safety sweep
file(GLOB stress_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/stress/*_test.cc)
foreach(src ${stress_tests})
  get_filename_component(name ${src} NAME_WE)
  glissade_test(${name} ${src} LIBS glissade_stress)
endforeach()

# the set-up scripts: deb-src entries derived from sample apt configurations (scripts/)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME deb_src_entries_test
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/scripts/deb_src_entries_test.py)

# A real single-node Slurm (munge, slurmctld, slurmd on localhost) running the job-array scripts
# of scripts/slurm/, their merged results against unsharded runs. Root only, and not in the
# default suite: `ctest --preset slurm`.
add_test(NAME slurm_shards_test
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_shards_test.sh $<TARGET_FILE:glissade> ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm_shards_test PROPERTIES LABELS slurm TIMEOUT 900 RUN_SERIAL ON)
