# User studies: protocols (what a study runs: parts, conditions, questionnaire, secondary task),
# the order in which each participant meets the conditions, and what a trial measures.
add_library(glissade_study_protocol STATIC
  protocol.cc
  condition_order.cc)
target_include_directories(glissade_study_protocol PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(glissade_study_protocol PUBLIC glissade::engine)

add_library(glissade_study STATIC
  stroop_task.cc
  trial_meter.cc)
target_link_libraries(glissade_study PUBLIC glissade_study_protocol)
