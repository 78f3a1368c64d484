# Google Benchmark suites: bench/*_bench.cpp, one executable each; `cmake --build --preset bench
# --target bench` builds and runs them all.
file(GLOB FOOTING_BENCHES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp")
set(FOOTING_BENCH_RUNS "")
foreach(src ${FOOTING_BENCHES})
  get_filename_component(name "${src}" NAME_WE)
  add_executable(${name} "${src}")
  target_link_libraries(${name} PRIVATE footing benchmark::benchmark)
  footing_target_options(${name})
  footing_lto(${name})
  target_compile_definitions(${name} PRIVATE FOOTING_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  list(APPEND FOOTING_BENCH_RUNS COMMAND ${name} --benchmark_repetitions=5 --benchmark_report_aggregates_only=true)
endforeach()
add_custom_target(bench ${FOOTING_BENCH_RUNS} DEPENDS ${FOOTING_BENCHES} USES_TERMINAL)

# The fixed workload whose instructions bench/instructions.sh counts (not a benchmark: not run by
# the `bench` target).
add_executable(count_poses count_poses.cpp)
target_link_libraries(count_poses PRIVATE footing)
footing_target_options(count_poses)
target_compile_definitions(count_poses PRIVATE FOOTING_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
footing_lto(count_poses)

# The hand model as tight C++ against footing's library on the same sweep (bench/reference/compare.py
# --hand-model runs it beside the CLI, NumPy and SciPy).
add_executable(hand_model hand_model.cpp)
target_link_libraries(hand_model PRIVATE footing)
footing_target_options(hand_model)
footing_lto(hand_model)
