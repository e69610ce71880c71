cmake_minimum_required(VERSION 3.20)
project(baryviz VERSION 0.1.0 LANGUAGES CXX)

# --- Determinism rules for the reference path (README, "Determinism") -------------------------
# No -ffast-math, no FMA contraction, no -march=native: every float operation that decides a
# pixel is the IEEE-754 operation written in the source, so GCC and Clang, -O0 and -O3 agree.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-ffp-contract=off -fno-fast-math -Wall -Wextra)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|i.86")
  # SSE2 arithmetic, never x87 extended precision.
  add_compile_options(-msse2 -mfpmath=sse)
endif()

option(BARYVIZ_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(BARYVIZ_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

option(BARYVIZ_OPENMP "Rasterize tiles in parallel with OpenMP (pixels are identical without it)" ON)

# --- Dependencies: Debian packages only (README, "Dependencies") ------------------------------
find_package(glm REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
if(BARYVIZ_OPENMP)
  find_package(OpenMP)
endif()

# --- Libraries --------------------------------------------------------------------------------
# One static library per part; the pipeline core knows nothing of meshes, curvature or OpenGL.
file(GLOB BARYVIZ_UTIL_SOURCES CONFIGURE_DEPENDS src/util/*.cpp)
add_library(baryviz_util STATIC ${BARYVIZ_UTIL_SOURCES})
target_include_directories(baryviz_util PUBLIC include)

file(GLOB BARYVIZ_PIPELINE_SOURCES CONFIGURE_DEPENDS src/pipeline/*.cpp)
add_library(baryviz_pipeline STATIC ${BARYVIZ_PIPELINE_SOURCES})
target_link_libraries(baryviz_pipeline PUBLIC baryviz_util glm::glm)
if(OpenMP_CXX_FOUND)
  target_link_libraries(baryviz_pipeline PUBLIC OpenMP::OpenMP_CXX)
  target_compile_definitions(baryviz_pipeline PUBLIC BARYVIZ_HAVE_OPENMP=1)
endif()

file(GLOB BARYVIZ_IMAGE_SOURCES CONFIGURE_DEPENDS src/image/*.cpp)
add_library(baryviz_image STATIC ${BARYVIZ_IMAGE_SOURCES})
target_link_libraries(baryviz_image PUBLIC baryviz_util PRIVATE PkgConfig::STB)

file(GLOB BARYVIZ_MESH_SOURCES CONFIGURE_DEPENDS src/mesh/*.cpp src/geometry/*.cpp)
add_library(baryviz_mesh STATIC ${BARYVIZ_MESH_SOURCES})
target_link_libraries(baryviz_mesh PUBLIC baryviz_util glm::glm PRIVATE tinyobjloader::tinyobjloader_double)
if(OpenMP_CXX_FOUND)
  target_link_libraries(baryviz_mesh PUBLIC OpenMP::OpenMP_CXX)
endif()

file(GLOB BARYVIZ_VIS_SOURCES CONFIGURE_DEPENDS src/vis/*.cpp)
add_library(baryviz_vis STATIC ${BARYVIZ_VIS_SOURCES})
target_link_libraries(baryviz_vis PUBLIC baryviz_pipeline baryviz_mesh baryviz_image)

# --- The command-line tool --------------------------------------------------------------------
file(GLOB BARYVIZ_CLI_SOURCES CONFIGURE_DEPENDS src/cli/*.cpp)
add_executable(baryviz ${BARYVIZ_CLI_SOURCES})
target_link_libraries(baryviz PRIVATE baryviz_vis)

# --- Tests ------------------------------------------------------------------------------------
include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
