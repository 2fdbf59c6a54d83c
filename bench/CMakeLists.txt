# Google Benchmark cases for the SPH fluid core: neighbour build, density pass, force pass and
# full step, each at 2e4 and 1e5 particles (5e5 in a separate registration) on 1 and 2 threads.
# Benchmarks run nightly, not as a gate. Plot the JSON output with scripts/plot_bench.py:
#   magsph_benchmarks --benchmark_out=bench.json --benchmark_out_format=json
#   scripts/plot_bench.py bench.json -o bench
find_package(benchmark REQUIRED)

file(GLOB MAGSPH_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(magsph_benchmarks ${MAGSPH_BENCH_SOURCES})
target_link_libraries(magsph_benchmarks PRIVATE magsph::core magsph_warnings benchmark::benchmark
                                                benchmark::benchmark_main)
# As for the library: sqrt without the errno branch, so that the cell-loop kernel vectorises.
target_compile_options(magsph_benchmarks PRIVATE -fno-math-errno)
