# Statistics for analysing user studies: descriptive summaries and the non-parametric tests,
# matching scipy 1.10. Boost.Math (header-only) supplies the normal, chi-square and binomial
# distributions.
find_package(Boost REQUIRED)

add_library(glissade_analysis STATIC statistics.cc)
target_include_directories(glissade_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(glissade_analysis PRIVATE Boost::headers)
