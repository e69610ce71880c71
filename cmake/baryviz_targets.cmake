# How baryviz's own targets are made (included by the top-level CMakeLists.txt).

# Settings for baryviz's own targets only, never for a user's: warnings, the sanitizers.
function(baryviz_target_settings target)
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    return()
  endif()
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  if(BARYVIZ_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                             -fno-sanitize-recover=all)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# `baryviz::<name>` for users: the name in the installed package (EXPORT_NAME) and the same name
# as an ALIAS for add_subdirectory / FetchContent builds.
function(baryviz_export_name target name)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "EXECUTABLE")
    add_executable(baryviz::${name} ALIAS ${target})
  else()
    add_library(baryviz::${name} ALIAS ${target})
  endif()
  set_property(GLOBAL APPEND PROPERTY BARYVIZ_EXPORTED_TARGETS ${target})
endfunction()

# One library per part: the *.cpp files of src/<dir>/ for each of DIRS; a part with no .cpp
# (header-only so far) is an INTERFACE library. Headers come from include/ in the build tree
# and from the installed include directory once installed.
#   baryviz_add_part(target EXPORT name DIRS dir... [PUBLIC dep...] [PRIVATE dep...])
function(baryviz_add_part target)
  cmake_parse_arguments(PART "" "EXPORT" "DIRS;PUBLIC;PRIVATE" ${ARGN})
  set(sources)
  foreach(dir ${PART_DIRS})
    file(GLOB found CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${dir}/*.cpp)
    list(APPEND sources ${found})
  endforeach()
  set(includes $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  if(sources)
    add_library(${target} STATIC ${sources})
    target_include_directories(${target} PUBLIC ${includes})
    target_link_libraries(${target} PUBLIC ${PART_PUBLIC} PRIVATE ${PART_PRIVATE})
    baryviz_target_settings(${target})
  else()
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE ${includes})
    target_link_libraries(${target} INTERFACE ${PART_PUBLIC} ${PART_PRIVATE})
  endif()
  baryviz_export_name(${target} ${PART_EXPORT})
endfunction()
