# baryviz as a subproject: FetchContent brings its source into this build, and the examples'
# own `find_package(baryviz)` is answered by it (OVERRIDE_FIND_PACKAGE, CMake >= 3.24), so the
# same example projects build unchanged against an installed package or a fetched source tree.
#
#   cmake -S examples/superbuild -B build-superbuild -DFETCHCONTENT_SOURCE_DIR_BARYVIZ=<checkout>
# or, to fetch it:  -DBARYVIZ_GIT_REPOSITORY=<your mirror of baryviz> -DBARYVIZ_GIT_TAG=<tag>
#
# A plain `add_subdirectory(path/to/baryviz)` works the same way for projects that vendor it:
# the targets baryviz::pipeline, baryviz::vis, ... exist afterwards; no find_package needed.
cmake_minimum_required(VERSION 3.24)
project(baryviz_superbuild LANGUAGES CXX)

set(BARYVIZ_GIT_REPOSITORY "" CACHE STRING "where to fetch baryviz from (unless FETCHCONTENT_SOURCE_DIR_BARYVIZ is set)")
set(BARYVIZ_GIT_TAG "main" CACHE STRING "the baryviz revision to fetch")
if(NOT FETCHCONTENT_SOURCE_DIR_BARYVIZ AND NOT BARYVIZ_GIT_REPOSITORY)
  message(FATAL_ERROR "set FETCHCONTENT_SOURCE_DIR_BARYVIZ to a baryviz checkout, or BARYVIZ_GIT_REPOSITORY")
endif()

include(FetchContent)
FetchContent_Declare(baryviz
  GIT_REPOSITORY "${BARYVIZ_GIT_REPOSITORY}"
  GIT_TAG "${BARYVIZ_GIT_TAG}"
  OVERRIDE_FIND_PACKAGE)
FetchContent_MakeAvailable(baryviz)  # baryviz's tests, CLI and install rules stay off here

add_subdirectory(../checkerboard checkerboard)
