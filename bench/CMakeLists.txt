# The benchmark: baryviz-bench (one measurement per process) and baryviz-bench-plot
# (the scaling plot as PNG), driven by bench/run.
#
# Two ways to build it:
#   * on its own, as bench/run does:  cmake -S bench -B build-bench && cmake --build build-bench
#     -- this directory is then the top-level project and pulls in the main project (its
#     libraries and the `baryviz` tool; tests off), so a benchmark build never touches the
#     main build directory;
#   * from the top-level CMakeLists.txt, with add_subdirectory(bench) (not needed by bench/run).
cmake_minimum_required(VERSION 3.21)
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  project(baryviz_bench LANGUAGES CXX)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type")
  endif()
  # The main project as a subproject, as a user's project would have it (no tests, no install
  # rules), but with its command-line tool, which bench/run measures too.
  set(BARYVIZ_BUILD_CLI ON CACHE BOOL "")
  add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/.. baryviz)
endif()

# The floating-point rules come with baryviz::pipeline (its usage requirements).
set(BARYVIZ_BENCH_FLAGS -Wall -Wextra)

add_executable(baryviz-bench src/main.cpp src/scenes.cpp src/memory.cpp src/backends.cpp)
target_compile_options(baryviz-bench PRIVATE ${BARYVIZ_BENCH_FLAGS})
target_compile_definitions(baryviz-bench PRIVATE BARYVIZ_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(baryviz-bench PRIVATE baryviz::vis)
if(TARGET baryviz::gl)
  target_link_libraries(baryviz-bench PRIVATE baryviz::gl)
endif()

add_executable(baryviz-bench-plot src/plot_main.cpp src/plot.cpp)
target_compile_options(baryviz-bench-plot PRIVATE ${BARYVIZ_BENCH_FLAGS})
target_link_libraries(baryviz-bench-plot PRIVATE baryviz::vis)
