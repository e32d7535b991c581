# examples/: a renderer-side user of the Evaluator. Builds alone against an installed btfcut
#   cmake -S examples -B build-ex -DCMAKE_PREFIX_PATH=<prefix>
# or inside the btfcut tree with -DBTFCUT_BUILD_EXAMPLES=ON.
cmake_minimum_required(VERSION 3.25)
project(btfcut_examples C CXX)
if(NOT TARGET btfcut::Evaluator)
  find_package(btfcut 0.1 REQUIRED)
endif()

add_executable(shade_plane shade_plane.cpp)
target_link_libraries(shade_plane PRIVATE btfcut::Evaluator)
target_compile_features(shade_plane PRIVATE cxx_std_20)

add_executable(shade_plane_c shade_plane_c.c)
target_link_libraries(shade_plane_c PRIVATE btfcut::Evaluator m)
