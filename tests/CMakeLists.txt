find_package(doctest REQUIRED)
include(doctest)

# One doctest executable per part (tests/<part>/*.cpp), linked only against what that part
# needs, and one ctest entry per doctest test case (labelled with the part) so that ctest's
# summary counts real tests and `ctest -L mesh` runs one part.
add_library(baryviz_test_main OBJECT test_main.cpp)
target_link_libraries(baryviz_test_main PUBLIC doctest::doctest)

function(baryviz_add_test_part part)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(baryviz_tests_${part} ${sources} $<TARGET_OBJECTS:baryviz_test_main>)
  target_link_libraries(baryviz_tests_${part} PRIVATE ${ARGN} doctest::doctest)
  target_include_directories(baryviz_tests_${part} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(baryviz_tests_${part} PRIVATE
    BARYVIZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BARYVIZ_CLI_PATH="$<TARGET_FILE:baryviz>")
  doctest_discover_tests(baryviz_tests_${part}
    TEST_PREFIX "${part}/"
    PROPERTIES LABELS ${part}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

baryviz_add_test_part(pipeline baryviz_pipeline baryviz_image)
baryviz_add_test_part(image baryviz_image)
baryviz_add_test_part(mesh baryviz_mesh)
baryviz_add_test_part(geometry baryviz_mesh)
baryviz_add_test_part(vis baryviz_vis)
# Tests that run the `baryviz` executable end to end (exit codes, error messages, files written).
baryviz_add_test_part(cli baryviz_vis)
# Both run the executable (the reference-image check re-runs each manifest command).
foreach(part vis cli)
  if(TARGET baryviz_tests_${part})
    add_dependencies(baryviz_tests_${part} baryviz)
  endif()
endforeach()
# The OpenGL backend (issue 5), only when it is built: rendered through EGL on Mesa's llvmpipe
# and compared with the reference; each test skips with a message where no context can be made.
if(BARYVIZ_HAVE_OPENGL)
  baryviz_add_test_part(gl baryviz_gl)
  if(TARGET baryviz_tests_gl)
    add_dependencies(baryviz_tests_gl baryviz)
  endif()
endif()
