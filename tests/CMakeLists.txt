find_package(doctest REQUIRED)
include(doctest)

# One doctest executable per part (tests/<part>/*.cpp), linked only against what that part
# needs, and one ctest entry per doctest test case (labelled with the part) so that ctest's
# summary counts real tests and `ctest -L mesh` runs one part.
add_library(baryviz_test_main OBJECT test_main.cpp)
target_link_libraries(baryviz_test_main PUBLIC doctest::doctest)
baryviz_target_settings(baryviz_test_main)

# Test code is compiled at -O1 in optimising builds, and without the raster stage's second, AVX2
# build (pipeline/instruction_set.hpp: BARYVIZ_NO_AVX2_RASTER). The library and the CLI the tests
# run keep the build type's -O3 and both raster builds, and the pixels are the same either way
# (the golden images are re-rendered with --baseline-isa). Measured on pipeline/test_stages.cpp
# (GCC 12, one idle core): 45.0 s at -O3 with both builds, 34.1 s at -O3 without the AVX2 one,
# 17.4 s at -O1 without it; tests were two thirds of a Release build's compile time, and CI builds
# them three times. A file whose subject is the optimised code itself is compiled as a user's
# build compiles it: listed here.
set(BARYVIZ_TESTS_AT_BUILD_LEVEL
  pipeline/test_determinism.cpp   # 1 vs N threads and tile sizes; the AVX2 build against the baseline
)

function(baryviz_add_test_part part)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(baryviz_tests_${part} ${sources} $<TARGET_OBJECTS:baryviz_test_main>)
  target_link_libraries(baryviz_tests_${part} PRIVATE ${ARGN} doctest::doctest)
  baryviz_target_settings(baryviz_tests_${part})
  target_include_directories(baryviz_tests_${part} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(baryviz_tests_${part} PRIVATE
    BARYVIZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BARYVIZ_CLI_PATH="$<TARGET_FILE:baryviz>")
  foreach(source ${sources})
    file(RELATIVE_PATH name ${CMAKE_CURRENT_SOURCE_DIR} ${source})
    if(NOT name IN_LIST BARYVIZ_TESTS_AT_BUILD_LEVEL)
      set_property(SOURCE ${source} APPEND PROPERTY COMPILE_OPTIONS
        $<$<CONFIG:Release,RelWithDebInfo,MinSizeRel>:-O1>)
      set_property(SOURCE ${source} APPEND PROPERTY COMPILE_DEFINITIONS BARYVIZ_NO_AVX2_RASTER)
    endif()
  endforeach()
  doctest_discover_tests(baryviz_tests_${part}
    TEST_PREFIX "${part}/"
    PROPERTIES LABELS ${part}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

baryviz_add_test_part(pipeline baryviz_pipeline baryviz_image)
baryviz_add_test_part(texture baryviz_pipeline)
# One file of the pipeline tests is compiled as a careless user's would be: fused multiply-adds
# on (source options come after the usage requirements, so they win), optimised so they are used.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(pipeline/contracted_draw.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=fast;-mfma;-O2")
  target_compile_definitions(baryviz_tests_pipeline PRIVATE BARYVIZ_TEST_CONTRACTED_DRAW=1)
endif()
baryviz_add_test_part(util baryviz_util)
baryviz_add_test_part(image baryviz_image)
baryviz_add_test_part(mesh baryviz_mesh)
baryviz_add_test_part(geometry baryviz_mesh)
baryviz_add_test_part(vis baryviz_vis)
# Golden-image checks: each test works in its own directory under the build tree.
baryviz_add_test_part(testing baryviz_testing nlohmann_json::nlohmann_json)
target_compile_definitions(baryviz_tests_testing PRIVATE
  BARYVIZ_TESTING_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/testing-scratch")
# The consumer examples' shaders, compiled with the library's own settings (examples/).
baryviz_add_test_part(examples baryviz_pipeline baryviz_mesh baryviz_image baryviz_testing)
target_include_directories(baryviz_tests_examples PRIVATE ${PROJECT_SOURCE_DIR}/examples)
# Tests that run the `baryviz` executable end to end (exit codes, error messages, files written).
baryviz_add_test_part(cli baryviz_vis nlohmann_json::nlohmann_json)
# These run the executable (the reference-image check re-runs each manifest command; geometry
# runs `baryviz curvature` on tiny and huge meshes).
foreach(part vis cli geometry)
  if(TARGET baryviz_tests_${part})
    add_dependencies(baryviz_tests_${part} baryviz)
  endif()
endforeach()
# The OpenGL backend, only when it is built: rendered through EGL on Mesa's llvmpipe
# and compared with the reference; each test skips with a message where no context can be made.
if(BARYVIZ_HAVE_OPENGL)
  baryviz_add_test_part(gl baryviz_gl)
  if(TARGET baryviz_tests_gl)
    add_dependencies(baryviz_tests_gl baryviz)
  endif()
endif()
# Fuzz harnesses, replayed over their committed corpus in every build (tests/fuzz/CMakeLists.txt).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()
