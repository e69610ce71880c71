# A user's own shader, verified against a GPU: a separate project that uses an installed baryviz.
#
#   cmake -S examples/checkerboard -B build-checkerboard -DCMAKE_PREFIX_PATH=<baryviz prefix>
#   cmake --build build-checkerboard
#   build-checkerboard/render_cpu out.png        # (a) the functors on the CPU reference
#   build-checkerboard/verify_gpu out/           # (b) the GLSL twin on the GPU, (c) the verdict
cmake_minimum_required(VERSION 3.21)
project(checkerboard LANGUAGES CXX)

# baryviz::pipeline carries C++20 and the floating-point flags the reference's pixels need, so
# nothing else is set here; gl is optional.
find_package(baryviz 0.1 REQUIRED OPTIONAL_COMPONENTS gl)

add_executable(render_cpu render_cpu.cpp)
target_link_libraries(render_cpu PRIVATE baryviz::pipeline baryviz::mesh baryviz::image)

if(TARGET baryviz::gl)
  add_executable(verify_gpu verify_gpu.cpp)
  target_link_libraries(verify_gpu PRIVATE baryviz::gl)
  target_compile_definitions(verify_gpu PRIVATE CHECKERBOARD_SHADER_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endif()
