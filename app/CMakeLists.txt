# app/: the glissade executable.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(SDL2 REQUIRED IMPORTED_TARGET sdl2)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
# OSMesa is the headless fallback where Mesa still has it (Debian 12 and 13; Mesa 25.1 removed
# it): built in if its header compiles, left out otherwise.
pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
if(OSMESA_FOUND)
  include(CheckCXXSourceCompiles)
  set(CMAKE_REQUIRED_INCLUDES ${OSMESA_INCLUDE_DIRS})
  set(CMAKE_REQUIRED_LIBRARIES ${OSMESA_LINK_LIBRARIES})
  check_cxx_source_compiles("#include <GL/osmesa.h>
    int main() { return OSMesaCreateContextAttribs(nullptr, nullptr) != nullptr; }"
    GLISSADE_OSMESA_HEADER_COMPILES)
  unset(CMAKE_REQUIRED_INCLUDES)
  unset(CMAKE_REQUIRED_LIBRARIES)
endif()
if(OSMESA_FOUND AND GLISSADE_OSMESA_HEADER_COMPILES)
  set(GLISSADE_HAVE_OSMESA ON)
else()
  set(GLISSADE_HAVE_OSMESA OFF)
  message(STATUS "OSMesa: not found or its header does not compile; headless rendering is EGL only")
endif()
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
find_program(GLAD_EXECUTABLE glad REQUIRED)

# The OpenGL 3.3 core loader, generated at build time by glad2 (Debian's python3-glad). It loads
# through the context's get-proc-address function: libGL is never linked.
set(glad_dir ${CMAKE_CURRENT_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${glad_dir}/src/gl.c ${glad_dir}/include/glad/gl.h
  COMMAND ${GLAD_EXECUTABLE} --quiet --api gl:core=3.3 --extensions= --reproducible
          --out-path ${glad_dir} c
  COMMENT "Generating the OpenGL 3.3 core loader with glad2"
  VERBATIM)
add_library(glissade_glad STATIC ${glad_dir}/src/gl.c)
target_include_directories(glissade_glad SYSTEM PUBLIC ${glad_dir}/include)
target_link_libraries(glissade_glad PUBLIC ${CMAKE_DL_LIBS})

# The EGL 1.5 loader for headless contexts, with glad's own library loader: libEGL.so.1 is
# opened at run time (so a machine without it still runs everything but headless frames).
set(glad_egl_dir ${CMAKE_CURRENT_BINARY_DIR}/glad-egl)
add_custom_command(
  OUTPUT ${glad_egl_dir}/src/egl.c ${glad_egl_dir}/include/glad/egl.h
  COMMAND ${GLAD_EXECUTABLE} --quiet --api egl=1.5 --reproducible --out-path ${glad_egl_dir}
          --extensions=EGL_EXT_platform_base,EGL_EXT_platform_device,EGL_EXT_device_base,EGL_EXT_device_enumeration,EGL_EXT_device_query,EGL_MESA_platform_surfaceless,EGL_KHR_surfaceless_context,EGL_KHR_no_config_context,EGL_KHR_create_context
          c --loader
  COMMENT "Generating the EGL 1.5 loader with glad2"
  VERBATIM)
add_library(glissade_glad_egl STATIC ${glad_egl_dir}/src/egl.c)
target_include_directories(glissade_glad_egl SYSTEM PUBLIC ${glad_egl_dir}/include)
target_link_libraries(glissade_glad_egl PUBLIC ${CMAKE_DL_LIBS})

# Dear ImGui: the core and SDL2 backend from Debian's libimgui.a; its OpenGL3 backend built from
# the source of the same Debian package (scripts/fetch-imgui-source) with the glad loader.
set(GLISSADE_IMGUI_SOURCE_DIR ${PROJECT_SOURCE_DIR}/.deps/imgui CACHE PATH
    "Debian's imgui source (scripts/fetch-imgui-source fetches it)")
set(imgui_gl3_source ${GLISSADE_IMGUI_SOURCE_DIR}/backends/imgui_impl_opengl3.cpp)
if(NOT EXISTS ${imgui_gl3_source})
  message(FATAL_ERROR "${imgui_gl3_source}: not found: expected Debian's imgui source; "
                      "run scripts/install-deps (or scripts/fetch-imgui-source)")
endif()
add_library(glissade_imgui_gl3 STATIC ${imgui_gl3_source})
target_compile_definitions(glissade_imgui_gl3 PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
target_compile_options(glissade_imgui_gl3 PRIVATE -include glad/gl.h -w)
pkg_get_variable(IMGUI_INCLUDEDIR imgui includedir)
target_include_directories(glissade_imgui_gl3 SYSTEM PUBLIC ${IMGUI_INCLUDEDIR}
                           ${IMGUI_INCLUDEDIR}/backends)
target_link_libraries(glissade_imgui_gl3 PUBLIC glissade_glad PkgConfig::IMGUI)

# Input: gamepad and keyboard state to a user command (no SDL, no GL).
add_library(glissade_app_input
  input/gamepad_mapping.cc
  input/gamepad_state.cc
  input/pad_teleop.cc
  input/virtual_gamepad_script.cc)
target_include_directories(glissade_app_input PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glissade_app_input PUBLIC glissade::engine)

# Rendering: the 3-D view and the panel over OpenGL 3.3 core, in a window or headless.
add_library(glissade_render
  render/camera.cc
  render/egl_context.cc
  render/gpu_mesh.cc
  render/headless_context.cc
  render/offscreen_framebuffer.cc
  $<IF:$<BOOL:${GLISSADE_HAVE_OSMESA}>,render/osmesa_context.cc,render/osmesa_missing.cc>
  render/png_writer.cc
  render/scene_renderer.cc
  render/shader_program.cc
  render/view_snapshot.cc)
target_include_directories(glissade_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glissade_render PUBLIC glissade::engine glissade_glad glissade_app_output
                      PRIVATE glissade_glad_egl PkgConfig::PNG
                      ${CMAKE_DL_LIBS})
if(GLISSADE_HAVE_OSMESA)
  # its header only: libOSMesa is opened at run time (osmesa_context.cc), not linked. Mesa 25's
  # <GL/osmesa.h> needs Mesa's own <GL/gl.h>, not glad's: that source stays out of the unity batch
  target_include_directories(glissade_render SYSTEM PRIVATE ${OSMESA_INCLUDE_DIRS})
  set_source_files_properties(render/osmesa_context.cc PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
endif()

# What a run writes (trace.csv, summary.json).
add_library(glissade_app_output
  output/run_summary.cc
  output/trace_writer.cc)
target_include_directories(glissade_app_output PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glissade_app_output PUBLIC glissade::engine nlohmann_json::nlohmann_json)

# The panel and the GUI session (SDL2 window, control thread, gamepads).
add_library(glissade_gui
  gui/camera_input.cc
  gui/control_loop.cc
  gui/gamepad_devices.cc
  gui/gl_window.cc
  gui/gui_session.cc
  gui/keyboard_teleop.cc
  gui/pad_lock_step.cc
  gui/panel.cc
  gui/panel_history.cc
  gui/panel_snapshot.cc)
target_include_directories(glissade_gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glissade_gui PUBLIC glissade_render glissade_app_input glissade_app_output
                      glissade_imgui_gl3 PkgConfig::SDL2 Threads::Threads)

# The desktop app in study mode: the participant's and the experimenter's windows over the GUI's
# pieces, driving a study session.
add_library(glissade_study_gui
  study_gui/automatic_experimenter.cc
  study_gui/back_buffer_png.cc
  study_gui/experimenter_window.cc
  study_gui/participant_window.cc
  study_gui/study_gui.cc)
target_include_directories(glissade_study_gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glissade_study_gui PUBLIC glissade_gui glissade_study)

# One machine's part of a sharded run (--shard K/N).
add_library(glissade_shard stress/shard.cc)
target_include_directories(glissade_shard PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glissade_shard PUBLIC glissade::engine)

# The adversarial safety sweep (glissade stress), and its shards merged.
add_library(glissade_stress stress/stress_merge.cc stress/stress_sweep.cc)
target_include_directories(glissade_stress PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glissade_stress PUBLIC glissade::engine glissade_shard nlohmann_json::nlohmann_json
                      PRIVATE Threads::Threads)

add_library(glissade_app_commands
  cli/analyze_command.cc
  cli/bench_command.cc
  cli/export_command.cc
  cli/frame_recorder.cc
  cli/human_settings.cc
  cli/inspect_command.cc
  cli/merge_command.cc
  cli/render_command.cc
  cli/replay_command.cc
  cli/robot_option.cc
  cli/run_command.cc
  cli/scan_command.cc
  cli/stress_command.cc
  cli/study_command.cc
  cli/study_power.cc)
target_include_directories(glissade_app_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glissade_app_commands PUBLIC glissade::engine glissade_gui glissade_study_gui glissade_study
                      glissade_stress
                      glissade_study_analysis nlohmann_json::nlohmann_json)

# Statistics for analysing user studies (scipy-matched non-parametric tests).
add_subdirectory(analysis)
# User-study protocols and the order of their conditions.
add_subdirectory(study)
# The crash-safe record of a user study (SQLite) and its CSV export.
add_subdirectory(record)

add_executable(glissade cli/main.cc)
target_link_libraries(glissade PRIVATE glissade_app_commands CLI11::CLI11)
