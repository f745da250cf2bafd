# app/: the glissade executable.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)

add_library(glissade_app_commands
  bench_command.cc
  inspect_command.cc
  run_command.cc
  trace_writer.cc)
target_include_directories(glissade_app_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glissade_app_commands PUBLIC glissade::engine nlohmann_json::nlohmann_json)

add_executable(glissade main.cc)
target_link_libraries(glissade PRIVATE glissade_app_commands CLI11::CLI11)
