# A user's golden-image tests: the checkerboard example's scene rendered by the CPU reference and
# checked against a PNG committed in golden/, from doctest, GoogleTest and Catch2 (each built
# when found; doctest is required).
#
#   cmake -S examples/golden_test -B build-golden -DCMAKE_PREFIX_PATH=<baryviz prefix>
#   cmake --build build-golden && ctest --test-dir build-golden --output-on-failure
#   BARYVIZ_UPDATE_GOLDEN=1 ctest --test-dir build-golden     # accept new images into golden/
#
# A failure leaves <name>.actual.png, .expected.png and .diff.png in build-golden/golden-out/<framework>/.
cmake_minimum_required(VERSION 3.21)
project(golden_test LANGUAGES CXX)

find_package(baryviz 0.1 REQUIRED)
find_package(doctest REQUIRED)
find_package(GTest)
find_package(Catch2 QUIET)

# Where the goldens are read (and written in update mode): in the source tree, committed.
set(GOLDEN_DIR "${CMAKE_CURRENT_SOURCE_DIR}/golden" CACHE PATH "directory of the golden PNGs")

enable_testing()

# One test executable; its failure images go to golden-out/<framework>/ in the build tree.
function(add_golden_test target framework source)
  add_executable(${target} ${source})
  target_link_libraries(${target} PRIVATE baryviz::pipeline baryviz::mesh baryviz::testing ${ARGN})
  target_compile_definitions(${target} PRIVATE
    GOLDEN_DIR="${GOLDEN_DIR}"
    GOLDEN_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/golden-out/${framework}")
  add_test(NAME ${target} COMMAND ${target})
  set_property(GLOBAL APPEND PROPERTY GOLDEN_TEST_FRAMEWORKS ${framework})
endfunction()

add_golden_test(golden_doctest doctest test_doctest.cpp doctest::doctest)
if(GTest_FOUND)
  add_golden_test(golden_gtest gtest test_gtest.cpp GTest::gtest_main)
endif()
if(Catch2_FOUND)
  if(Catch2_VERSION VERSION_GREATER_EQUAL 3)
    add_golden_test(golden_catch2 catch2 test_catch2.cpp Catch2::Catch2WithMain)
    target_compile_definitions(golden_catch2 PRIVATE GOLDEN_TEST_CATCH2_V3=1)
  else()
    add_golden_test(golden_catch2 catch2 test_catch2.cpp Catch2::Catch2)
  endif()
endif()
get_property(frameworks GLOBAL PROPERTY GOLDEN_TEST_FRAMEWORKS)
message(STATUS "golden_test: tests for ${frameworks}")
