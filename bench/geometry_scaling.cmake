# The geometry benchmark program that bench/geometry_scaling.py runs (load, topology and curvature
# timings with peak memory). Included from the top CMakeLists.txt: include(bench/geometry_scaling.cmake)
add_executable(baryviz_bench_geometry ${CMAKE_CURRENT_LIST_DIR}/geometry_scaling.cpp)
target_link_libraries(baryviz_bench_geometry PRIVATE baryviz_mesh)
