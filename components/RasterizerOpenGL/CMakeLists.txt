# components/RasterizerOpenGL: rasterizes mesh scenes through OpenGL (GLFW context, libepoxy loader)
# into per-pixel BTF coordinates (thesis 6.5, App. D). Shaders are data/shaders/*, embedded.
# Without GLFW or libepoxy the component is left out and the Previewer's type="opengl" says so.
find_package(glfw3 QUIET)
find_package(OpenGL QUIET)
pkg_check_modules(epoxy QUIET IMPORTED_TARGET epoxy)
find_package(glm REQUIRED)
if(NOT glfw3_FOUND OR NOT epoxy_FOUND OR NOT OpenGL_FOUND)
  message(WARNING "RasterizerOpenGL: GLFW, OpenGL or libepoxy not found (scripts/install-deps.sh); "
                  "the OpenGL rasterizer and previewer_int are not built")
  return()
endif()

file(GLOB rasterizer_gl_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rasterizer_gl/*.cpp)
add_library(btfcut_rasterizer_gl STATIC ${rasterizer_gl_sources})
add_library(btfcut::rasterizer_gl ALIAS btfcut_rasterizer_gl)
target_include_directories(btfcut_rasterizer_gl PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(btfcut_rasterizer_gl PUBLIC btfcut::tools glm::glm glfw PkgConfig::epoxy
                      PRIVATE btfcut_warnings)
btfcut_embed_directory(TARGET btfcut_rasterizer_gl NAME ShaderSources DIR ${BTFCUT_DATA_DIR}/shaders
                       GLOB *.vert *.frag *.glsl)
