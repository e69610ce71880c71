find_package(doctest REQUIRED)
include(doctest)

file(GLOB_RECURSE BARYVIZ_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
add_executable(baryviz_tests test_main.cpp ${BARYVIZ_TEST_SOURCES})
target_link_libraries(baryviz_tests PRIVATE baryviz_vis doctest::doctest)
target_compile_definitions(baryviz_tests PRIVATE
  BARYVIZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BARYVIZ_CLI_PATH="$<TARGET_FILE:baryviz>")
add_dependencies(baryviz_tests baryviz)

# One ctest entry per doctest test case, so ctest's summary counts real tests.
doctest_discover_tests(baryviz_tests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
