# libFuzzer targets for every reader of outside input (GLISSADE_FUZZ=ON, with clang; the
# `fuzz` preset builds everything with ASan and UBSan). scripts/fuzz builds and runs them on a
# seed corpus from assets/.
foreach(target robot scene protocol urdf mesh command_csv)
  add_executable(fuzz_${target} fuzz_${target}.cc)
  target_include_directories(fuzz_${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_robot PRIVATE glissade::engine)
target_link_libraries(fuzz_scene PRIVATE glissade::engine)
target_link_libraries(fuzz_protocol PRIVATE glissade_study_protocol)
target_link_libraries(fuzz_urdf PRIVATE glissade::engine)
target_link_libraries(fuzz_mesh PRIVATE glissade::engine)
target_link_libraries(fuzz_command_csv PRIVATE glissade::engine glissade_app_input)
