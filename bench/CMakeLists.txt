# Benchmarks (Google Benchmark): printed figures, never run as tests. scripts/bench.sh runs them.
find_package(benchmark REQUIRED)
add_executable(bench_alpha alpha_bench.cpp)
target_link_libraries(bench_alpha PRIVATE forehand_tools benchmark::benchmark)
target_compile_definitions(bench_alpha PRIVATE FOREHAND_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_density density_bench.cpp)
target_link_libraries(bench_density PRIVATE forehand_apps benchmark::benchmark)

add_executable(bench_helm helm_bench.cpp)
target_link_libraries(bench_helm PRIVATE forehand_apps benchmark::benchmark)

# Not a Google Benchmark: the shoreside bus traffic of an N-vessel fleet, for scripts/bench_viewer.sh.
add_executable(bench_viewer_load viewer_load.cpp)
target_link_libraries(bench_viewer_load PRIVATE forehand_runtime lcm::lcm)

add_executable(bench_ais ais_bench.cpp)
target_link_libraries(bench_ais PRIVATE forehand_core benchmark::benchmark)
target_compile_definitions(bench_ais PRIVATE FOREHAND_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
