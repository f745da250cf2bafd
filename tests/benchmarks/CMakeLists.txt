# Benchmark programs (Google Benchmark). Speed is measured here and reported, never asserted.
find_package(benchmark REQUIRED)
add_executable(tick_benchmark tick_benchmark.cc)
target_link_libraries(tick_benchmark PRIVATE glissade::engine benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(tick_benchmark PRIVATE GLISSADE_BENCH_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
