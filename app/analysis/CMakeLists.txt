# Statistics for analysing user studies: descriptive summaries and the non-parametric tests,
# matching scipy 1.10. Boost.Math (header-only) supplies the normal, chi-square and binomial
# distributions.
find_package(Boost REQUIRED)

add_library(glissade_analysis STATIC statistics.cc)
target_include_directories(glissade_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(glissade_analysis PRIVATE Boost::headers)

# The report of a user study from its database: per-participant results, the thesis's tables
# and figures (SVG) and tests, written as Markdown and JSON. The engine supplies InputError and
# yaml-cpp (the protocol text stored with each session).
find_package(nlohmann_json REQUIRED)
add_library(glissade_study_analysis STATIC
  report_figures.cc
  report_json.cc
  report_markdown.cc
  study_report.cc
  study_results.cc
  svg_chart.cc)
target_include_directories(glissade_study_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# nlohmann_json public: its users (`glissade analyze`, the tests) read and write the JSON too
target_link_libraries(glissade_study_analysis
  PUBLIC glissade_analysis glissade_study_record glissade::engine nlohmann_json::nlohmann_json)
