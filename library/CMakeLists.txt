# library/: btfcut's common code. Two targets so that the decode library needs no image I/O:
#   btfcut::common  - errors, logging, config, CLI, OpenCL, coordinates, BTF formats
#   btfcut::imageio - reading and writing images through OpenImageIO
file(GLOB_RECURSE common_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/btfcut/*.cpp)
list(FILTER common_sources EXCLUDE REGEX "/btfcut/image/")
find_package(glm REQUIRED)  # header-only (libglm-dev): dvec3 for directions
add_library(btfcut_common STATIC ${common_sources})
add_library(btfcut::common ALIAS btfcut_common)
target_include_directories(btfcut_common PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  # headers shared by OpenCL C kernels and their C++ references
  $<BUILD_INTERFACE:${BTFCUT_DATA_DIR}/OpenCL>)
target_compile_definitions(btfcut_common PUBLIC
  CL_HPP_TARGET_OPENCL_VERSION=120 CL_HPP_MINIMUM_OPENCL_VERSION=120 CL_HPP_ENABLE_EXCEPTIONS
  PRIVATE BTFCUT_SOURCE_DATA_DIR="${BTFCUT_DATA_DIR}" BTFCUT_DATA_DIR_FROM_BIN="${BTFCUT_DATA_DIR_FROM_BIN}")
target_link_libraries(btfcut_common
  PUBLIC fmt::fmt OpenCL::OpenCL pugixml::pugixml nlohmann_json::nlohmann_json CLI11::CLI11
         ZLIB::ZLIB Threads::Threads glm::glm
  PRIVATE Imath::Imath btfcut_warnings)
btfcut_add_revision(TARGET btfcut_common)  # btf::Version(), btf::GitRevision() (btfcut/version.h)
btfcut_embed_directory(TARGET btfcut_common NAME OpenclSources DIR ${BTFCUT_DATA_DIR}/OpenCL
                       GLOB *.cl *.h)

file(GLOB_RECURSE imageio_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/btfcut/image/*.cpp)
add_library(btfcut_imageio STATIC ${imageio_sources})
add_library(btfcut::imageio ALIAS btfcut_imageio)
target_link_libraries(btfcut_imageio PUBLIC btfcut_common PkgConfig::OpenImageIO PRIVATE btfcut_warnings)
