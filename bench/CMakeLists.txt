# The benchmark (issue 6): baryviz-bench (one measurement per process) and baryviz-bench-plot
# (the scaling plot as PNG), driven by bench/run.
#
# Two ways to build it:
#   * on its own, as bench/run does:  cmake -S bench -B build-bench && cmake --build build-bench
#     -- this directory is then the top-level project and pulls in the main project (its
#     libraries and the `baryviz` tool; tests off), so a benchmark build never touches the
#     main build directory;
#   * from the top-level CMakeLists.txt, with add_subdirectory(bench) (not needed by bench/run).
cmake_minimum_required(VERSION 3.20)
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  project(baryviz_bench LANGUAGES CXX)
  set(BUILD_TESTING OFF CACHE BOOL "the benchmark build has no tests" FORCE)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/.. baryviz)
endif()

# Same floating-point rules as the main project (no -ffast-math, no contraction).
set(BARYVIZ_BENCH_FLAGS -ffp-contract=off -fno-fast-math -Wall -Wextra)

add_executable(baryviz-bench src/main.cpp src/scenes.cpp src/memory.cpp src/backends.cpp)
target_compile_options(baryviz-bench PRIVATE ${BARYVIZ_BENCH_FLAGS})
target_compile_features(baryviz-bench PRIVATE cxx_std_20)
target_compile_definitions(baryviz-bench PRIVATE BARYVIZ_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(baryviz-bench PRIVATE baryviz_vis)
if(TARGET baryviz_gl)
  target_link_libraries(baryviz-bench PRIVATE baryviz_gl)
endif()

add_executable(baryviz-bench-plot src/plot_main.cpp src/plot.cpp)
target_compile_options(baryviz-bench-plot PRIVATE ${BARYVIZ_BENCH_FLAGS})
target_compile_features(baryviz-bench-plot PRIVATE cxx_std_20)
target_link_libraries(baryviz-bench-plot PRIVATE baryviz_vis)
