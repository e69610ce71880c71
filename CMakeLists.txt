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
# One static library per part (src/<part>/*.cpp); the pipeline core knows nothing of meshes,
# curvature or OpenGL. A part with no .cpp yet (header-only so far) is an INTERFACE library.
function(baryviz_add_part target)
  cmake_parse_arguments(PART "" "" "DIRS;PUBLIC;PRIVATE" ${ARGN})
  set(sources)
  foreach(dir ${PART_DIRS})
    file(GLOB found CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${dir}/*.cpp)
    list(APPEND sources ${found})
  endforeach()
  if(sources)
    add_library(${target} STATIC ${sources})
    target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR}/include)
    target_link_libraries(${target} PUBLIC ${PART_PUBLIC} PRIVATE ${PART_PRIVATE})
  else()
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE ${PROJECT_SOURCE_DIR}/include)
    target_link_libraries(${target} INTERFACE ${PART_PUBLIC} ${PART_PRIVATE})
  endif()
endfunction()

set(BARYVIZ_OPENMP_TARGET)
if(OpenMP_CXX_FOUND)
  set(BARYVIZ_OPENMP_TARGET OpenMP::OpenMP_CXX)
  add_compile_definitions(BARYVIZ_HAVE_OPENMP=1)
endif()

baryviz_add_part(baryviz_util DIRS util)
baryviz_add_part(baryviz_pipeline DIRS pipeline PUBLIC baryviz_util glm::glm ${BARYVIZ_OPENMP_TARGET})
baryviz_add_part(baryviz_image DIRS image PUBLIC baryviz_util PRIVATE PkgConfig::STB)
baryviz_add_part(baryviz_mesh DIRS mesh geometry PUBLIC baryviz_util glm::glm ${BARYVIZ_OPENMP_TARGET}
                 PRIVATE tinyobjloader::tinyobjloader_double)
baryviz_add_part(baryviz_vis DIRS vis PUBLIC baryviz_pipeline baryviz_mesh baryviz_image)
# --- The command-line tool --------------------------------------------------------------------
file(GLOB BARYVIZ_CLI_SOURCES CONFIGURE_DEPENDS src/cli/*.cpp)
add_executable(baryviz ${BARYVIZ_CLI_SOURCES})
target_link_libraries(baryviz PRIVATE baryviz_vis)

# --- The OpenGL backend (issue 5): optional -------------------------------------------------
# BARYVIZ_OPENGL=AUTO (default) builds it when libepoxy (the GL and EGL function loader), EGL and
# GLFW are found with pkg-config; ON requires them (so does AUTO when the environment has
# BARYVIZ_REQUIRE_GL=1, as .ci/run sets); OFF leaves it out. Everything else builds and passes
# without it; the CLI's GL pieces are behind BARYVIZ_HAVE_OPENGL (set by baryviz_gl).
set(BARYVIZ_OPENGL AUTO CACHE STRING "OpenGL backend: AUTO (when libepoxy, EGL and GLFW are found), ON or OFF")
set_property(CACHE BARYVIZ_OPENGL PROPERTY STRINGS AUTO ON OFF)
set(BARYVIZ_HAVE_OPENGL OFF)
if(BARYVIZ_OPENGL STREQUAL "AUTO" OR BARYVIZ_OPENGL)
  pkg_check_modules(EPOXY IMPORTED_TARGET epoxy)
  pkg_check_modules(EGL IMPORTED_TARGET egl)
  pkg_check_modules(GLFW IMPORTED_TARGET glfw3)
  if(EPOXY_FOUND AND EGL_FOUND AND GLFW_FOUND)
    set(BARYVIZ_HAVE_OPENGL ON)
  elseif(NOT BARYVIZ_OPENGL STREQUAL "AUTO" OR "$ENV{BARYVIZ_REQUIRE_GL}" STREQUAL "1")  # CI: .ci/run
    message(FATAL_ERROR "BARYVIZ_OPENGL=${BARYVIZ_OPENGL} but libepoxy, EGL or GLFW was not found "
                        "(Debian: libepoxy-dev libegl-dev libglfw3-dev; or BARYVIZ_WITH_GL=1 scripts/install-deps)")
  endif()
endif()
message(STATUS "baryviz OpenGL backend: ${BARYVIZ_HAVE_OPENGL}")
if(BARYVIZ_HAVE_OPENGL)
  add_subdirectory(src/gl)
  target_link_libraries(baryviz PRIVATE baryviz_gl)
endif()

# --- Tests ------------------------------------------------------------------------------------
include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
