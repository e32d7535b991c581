# utils/Previewer: offline preview images (rasterizers x samplers, scenes with directional and
# environment lights) and image comparison. btfcut::previewer holds all logic; `previewer` is thin.
find_package(glm REQUIRED)

file(GLOB previewer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/preview/*.cpp)
add_library(btfcut_previewer STATIC ${previewer_sources})
add_library(btfcut::previewer ALIAS btfcut_previewer)
target_include_directories(btfcut_previewer PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(btfcut_previewer PUBLIC btfcut::tools btfcut::imageio glm::glm
                      PRIVATE Threads::Threads btfcut_warnings)
# The codeBTF sampler decodes through the Evaluator's public API only (btfcut/evaluator.h).
target_link_libraries(btfcut_previewer PUBLIC btfcut::Evaluator)

add_executable(previewer main.cpp)
target_link_libraries(previewer PRIVATE btfcut::previewer btfcut_warnings)

# type="opengl" (preview/opengl_rasterizer.cpp) when components/RasterizerOpenGL could be built.
if(TARGET btfcut::rasterizer_gl)
  target_link_libraries(btfcut_previewer PUBLIC btfcut::rasterizer_gl)
  target_compile_definitions(btfcut_previewer PUBLIC BTFCUT_HAVE_OPENGL=1)
endif()
