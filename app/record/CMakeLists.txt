# The crash-safe record of a user study: one SQLite database per study (WAL mode, samples
# committed in batches) and its export to tidy CSV. SQLite's C API is used directly.
find_package(SQLite3 REQUIRED)

add_library(glissade_study_record STATIC
  csv_export.cc
  sample_writer.cc
  sqlite_handles.cc
  study_database.cc
  study_merge.cc
  study_query.cc
  study_rows.cc
  writer_lock.cc)
target_include_directories(glissade_study_record PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# public: the headers hold SQLite handles (sqlite_handles.h)
target_link_libraries(glissade_study_record PUBLIC SQLite::SQLite3)
