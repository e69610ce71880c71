# The geometry benchmark program that bench/geometry_scaling.py runs (load, topology and curvature
# timings with peak memory). One line includes it, from bench/CMakeLists.txt:
#   include(${CMAKE_CURRENT_SOURCE_DIR}/geometry_scaling.cmake)
# or from the top-level CMakeLists.txt, after the libraries:
#   include(bench/geometry_scaling.cmake)
add_executable(baryviz_bench_geometry ${CMAKE_CURRENT_LIST_DIR}/geometry_scaling.cpp)
target_compile_options(baryviz_bench_geometry PRIVATE -Wall -Wextra)
target_link_libraries(baryviz_bench_geometry PRIVATE baryviz::mesh)
