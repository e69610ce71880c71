# The OpenGL backend: libbaryviz_gl (baryviz::gl), built only with BARYVIZ_OPENGL (top-level
# CMakeLists.txt). GLSL lives in shaders/*.glsl and is embedded into the library at build time.
file(GLOB BARYVIZ_GL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB BARYVIZ_GLSL_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.glsl)
set(BARYVIZ_GLSL_CPP ${CMAKE_CURRENT_BINARY_DIR}/generated/shader_sources.cpp)
add_custom_command(
  OUTPUT ${BARYVIZ_GLSL_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${BARYVIZ_GLSL_CPP} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/shaders
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${BARYVIZ_GLSL_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding GLSL shaders"
  VERBATIM)

add_library(baryviz_gl STATIC ${BARYVIZ_GL_SOURCES} ${BARYVIZ_GLSL_CPP})
target_include_directories(baryviz_gl PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# libepoxy is public: a user program that draws its own shaders calls GL through it, as we do.
target_link_libraries(baryviz_gl PUBLIC baryviz_vis PkgConfig::baryviz_epoxy PRIVATE PkgConfig::baryviz_glfw)
target_compile_definitions(baryviz_gl PUBLIC BARYVIZ_HAVE_OPENGL=1)
baryviz_target_settings(baryviz_gl)
baryviz_export_name(baryviz_gl gl)
