# Turns the GLSL files under src/gl/shaders/ into one C++ file of string constants, so the
# binary carries its shaders (run at build time: cmake -DOUTPUT=... -DSOURCE_DIR=... -P this).
#
# Each file becomes a raw string literal; the table is what shader_sources.hpp declares. The file
# names (relative to SOURCE_DIR) are the names `#include "..."` lines and the mode table use.
cmake_minimum_required(VERSION 3.20)
if(NOT OUTPUT OR NOT SOURCE_DIR)
  message(FATAL_ERROR "embed_shaders.cmake: set OUTPUT and SOURCE_DIR")
endif()
file(GLOB files RELATIVE "${SOURCE_DIR}" "${SOURCE_DIR}/*.glsl")
list(SORT files)
set(delimiter "baryviz_glsl")
set(body "")
set(table "")
set(index 0)
foreach(name ${files})
  file(READ "${SOURCE_DIR}/${name}" text)
  string(FIND "${text}" ")${delimiter}\"" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "embed_shaders.cmake: ${name} contains the raw-string delimiter")
  endif()
  string(APPEND body "constexpr char k_file_${index}[] = R\"${delimiter}(${text})${delimiter}\";\n")
  string(APPEND table "        {\"${name}\", k_file_${index}},\n")
  math(EXPR index "${index} + 1")
endforeach()
set(content "// Generated from src/gl/shaders/*.glsl by src/gl/embed_shaders.cmake. Do not edit.
#include \"baryviz/gl/shader_sources.hpp\"

namespace baryviz::gl {

namespace {
${body}}  // namespace

std::span<const ShaderSourceFile> shader_source_files() {
    static const ShaderSourceFile files[] = {
${table}    };
    return files;
}

}  // namespace baryviz::gl
")
# Only touch the output when it changes, so an unchanged shader set rebuilds nothing.
if(EXISTS "${OUTPUT}")
  file(READ "${OUTPUT}" old)
  if(old STREQUAL content)
    return()
  endif()
endif()
file(WRITE "${OUTPUT}" "${content}")
