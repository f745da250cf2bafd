# User studies: protocols (what a study runs: parts, conditions, questionnaire, secondary task),
# the order in which each participant meets the conditions, and what a trial measures.
add_library(glissade_study_protocol STATIC
  protocol.cc
  condition_order.cc)
target_include_directories(glissade_study_protocol PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(glissade_study_protocol PUBLIC glissade::engine)

# running studies: recorded trials, the synthetic participants
find_package(nlohmann_json REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
add_library(glissade_study STATIC
  experimenter_script.cc
  participant_screen.cc
  stroop_run.cc
  study_session.cc
  study_trial.cc
  trial_recorder.cc
  synthetic_study.cc
  trial_replay.cc
  trial_meter.cc)
target_link_libraries(glissade_study PUBLIC glissade_study_protocol glissade_study_record
                      nlohmann_json::nlohmann_json PRIVATE PkgConfig::XXHASH)
