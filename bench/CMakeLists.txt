# Micro-benchmarks: every bench/bench_*.cpp in one executable with its own main()
# (so benchmark::benchmark, not benchmark_main).
file(GLOB _dq_bench_srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp")
list(SORT _dq_bench_srcs)
add_executable(dualquat_bench ${_dq_bench_srcs})
target_link_libraries(dualquat_bench PRIVATE
  dualquat::dualquat dualquat::glm benchmark::benchmark dualquat::warnings)

# The machine note of the summary names the flags the benchmark was compiled with.
if(CMAKE_CONFIGURATION_TYPES)
  set(_dq_bench_flags "${CMAKE_CXX_FLAGS}")
  foreach(_cfg IN LISTS CMAKE_CONFIGURATION_TYPES)
    string(TOUPPER "${_cfg}" _cfg_up)
    string(APPEND _dq_bench_flags "$<$<CONFIG:${_cfg}>: ${CMAKE_CXX_FLAGS_${_cfg_up}}>")
  endforeach()
else()
  string(TOUPPER "${CMAKE_BUILD_TYPE}" _dq_bt)
  set(_dq_bench_flags "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_dq_bt}}")
endif()
string(STRIP "${_dq_bench_flags}" _dq_bench_flags)
target_compile_definitions(dualquat_bench PRIVATE
  "DUALQUAT_BENCH_CXX_FLAGS=\"${_dq_bench_flags}\""
  "DUALQUAT_BENCH_BUILD_TYPE=\"$<CONFIG>\"")

# `cmake --build <dir> --target run_benchmarks` (or `cmake --workflow --preset bench`)
# builds and runs the benchmark; results also go to <build>/bench/bench_results.json (every
# repetition) and the summary as a Markdown table to <build>/bench/bench_summary.md.
# 9 interleaved repetitions of 0.1 s each: medians that survive a noisy machine, ~1 min in all.
set(DUALQUAT_BENCH_ARGS
    "--benchmark_min_time=0.1 --benchmark_repetitions=9 --benchmark_enable_random_interleaving=true --benchmark_display_aggregates_only=true"
    CACHE STRING
    "Arguments for run_benchmarks. Bare seconds: benchmark 1.7 rejects the 0.1s form, 1.8+ accepts both")
separate_arguments(_dq_bench_args UNIX_COMMAND "${DUALQUAT_BENCH_ARGS}")
add_custom_target(run_benchmarks
  COMMAND dualquat_bench ${_dq_bench_args}
          --benchmark_out=${CMAKE_CURRENT_BINARY_DIR}/bench_results.json
          --benchmark_out_format=json
          --dq_markdown=${CMAKE_CURRENT_BINARY_DIR}/bench_summary.md
  DEPENDS dualquat_bench
  USES_TERMINAL
  COMMENT "Running dualquat micro-benchmarks"
  VERBATIM)

# The realistic workload of bench_skinning.cpp: a character from assimp-testmodels, read with
# Assimp, when both are installed.
find_package(assimp CONFIG QUIET)
if(TARGET assimp::assimp AND EXISTS "/usr/share/assimp/models/X/Testwuson.X")
  target_link_libraries(dualquat_bench PRIVATE assimp::assimp)
  target_include_directories(dualquat_bench PRIVATE "${PROJECT_SOURCE_DIR}/examples")
  target_compile_definitions(dualquat_bench PRIVATE DUALQUAT_BENCH_HAVE_ASSIMP
    "DUALQUAT_BENCH_CHARACTER=\"/usr/share/assimp/models/X/Testwuson.X\"")
endif()
