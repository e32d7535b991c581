# utils/PreviewerInteractive: `previewer_int`, the interactive GLFW previewer (thesis 6.5.1, Fig.
# 6.11). btfcut::previewer_int holds the logic (tests link it); the executable is a thin main.
if(NOT TARGET btfcut::rasterizer_gl)
  message(WARNING "previewer_int needs components/RasterizerOpenGL (GLFW, libepoxy): not built")
  return()
endif()
file(GLOB previewer_int_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/interactive/*.cpp)
add_library(btfcut_previewer_int STATIC ${previewer_int_sources})
add_library(btfcut::previewer_int ALIAS btfcut_previewer_int)
target_include_directories(btfcut_previewer_int PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(btfcut_previewer_int PUBLIC btfcut::previewer btfcut::rasterizer_gl btfcut::Evaluator
                      PRIVATE btfcut_warnings)

add_executable(previewer_int main.cpp)
target_link_libraries(previewer_int PRIVATE btfcut::previewer_int btfcut_warnings)
