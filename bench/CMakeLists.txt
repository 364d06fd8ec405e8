# Micro-benchmarks: every bench/bench_*.cpp in one executable with its own main()
# (so benchmark::benchmark, not benchmark_main).
file(GLOB _dq_bench_srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp")
list(SORT _dq_bench_srcs)
add_executable(dualquat_bench ${_dq_bench_srcs})
target_link_libraries(dualquat_bench PRIVATE
  dualquat::dualquat dualquat::glm benchmark::benchmark dualquat::warnings)

# `cmake --build <dir> --target run_benchmarks` (or `cmake --workflow --preset bench`)
# builds and runs the benchmark; results also go to <build>/bench/bench_results.json.
set(DUALQUAT_BENCH_ARGS "--benchmark_min_time=0.1" CACHE STRING
    "Arguments for run_benchmarks. Bare seconds: benchmark 1.7 rejects the 0.1s form, 1.8+ accepts both")
separate_arguments(_dq_bench_args UNIX_COMMAND "${DUALQUAT_BENCH_ARGS}")
add_custom_target(run_benchmarks
  COMMAND dualquat_bench ${_dq_bench_args}
          --benchmark_out=${CMAKE_CURRENT_BINARY_DIR}/bench_results.json
          --benchmark_out_format=json
  DEPENDS dualquat_bench
  USES_TERMINAL
  COMMENT "Running dualquat micro-benchmarks"
  VERBATIM)
