# library/: btfcut's shared code, in targets that follow what links them (issue 16):
#   btfcut::common  - errors, logging, version, config, CLI, io, geometry, OpenCL host code, utils
#   btfcut::decode  - what a decoder needs: the codeBTF reader, codebook layout and unpacking,
#                     Huffman decoding, the pipeline layout, the texel decode reference, the factor decoder
#   btfcut::encode  - what only the encoder needs: the codeBTF writer, codebook packing, Huffman
#                     code lengths, header writers, the factorization (factor/, Eigen)
#   btfcut::formats - the tools' other files: tempBTF, onionBTF, stateBTF, pcaBTF, the texel container
#   btfcut::imageio - reading and writing images through OpenImageIO
#   btfcut::kernels - every OpenCL source of data/OpenCL, embedded (the tools)
#   btfcut::evaluator_kernels - only the Evaluator's OpenCL sources (evaluator/ and the common/ headers it includes)
#   btfcut::tools   - all of the above but the Evaluator's kernels: what the executables link
# common brings one kernel set: btfcut::kernels, or the Evaluator's where the binary being linked
# has the property BTFCUT_EVALUATOR_KERNELS.
# The Evaluator links common + decode + evaluator_kernels only; tests/components/evaluator's
# library_contents test fails if encoder code or another tool's kernel reaches its shared library.
find_package(glm REQUIRED)  # header-only (libglm-dev): dvec3 for directions
set(src ${CMAKE_CURRENT_SOURCE_DIR}/btfcut)

set(decode_sources
  formats/code_btf.cpp formats/checked_header.cpp formats/material_codec.cpp formats/file_kind.cpp
  formats/onion_btf_header.cpp formats/factor_section.cpp formats/decoded_texels.cpp
  mlvq/codebook.cpp mlvq/decoded_bounds.cpp mlvq/huffman.cpp mlvq/pipeline_layout.cpp mlvq/symmetry.cpp mlvq/reference_decoder.cpp
  factor/factor_decoder.cpp)
set(encode_sources
  formats/code_btf_writer.cpp formats/checked_header_writer.cpp formats/material_codec_writer.cpp
  formats/factor_section_writer.cpp
  mlvq/codebook_packing.cpp mlvq/huffman_lengths.cpp)
list(TRANSFORM decode_sources PREPEND ${src}/)
list(TRANSFORM encode_sources PREPEND ${src}/)
file(GLOB factor_encode_sources CONFIGURE_DEPENDS ${src}/factor/*.cpp)
list(REMOVE_ITEM factor_encode_sources ${decode_sources})  # the factor decoder is a decoder's
list(APPEND encode_sources ${factor_encode_sources})
# Every other file of formats/ belongs to the tools' formats target (new readers land there).
file(GLOB formats_sources CONFIGURE_DEPENDS ${src}/formats/*.cpp)
list(REMOVE_ITEM formats_sources ${decode_sources} ${encode_sources})
file(GLOB_RECURSE common_sources CONFIGURE_DEPENDS ${src}/*.cpp)
list(FILTER common_sources EXCLUDE REGEX "/btfcut/(image|formats|mlvq|factor)/")

add_library(btfcut_common STATIC ${common_sources})
add_library(btfcut::common ALIAS btfcut_common)
target_include_directories(btfcut_common PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  # headers shared by OpenCL C kernels and their C++ references
  $<BUILD_INTERFACE:${BTFCUT_DATA_DIR}/OpenCL>)
target_compile_definitions(btfcut_common PUBLIC
  CL_HPP_TARGET_OPENCL_VERSION=120 CL_HPP_MINIMUM_OPENCL_VERSION=120 CL_HPP_ENABLE_EXCEPTIONS
  PRIVATE BTFCUT_SOURCE_DATA_DIR="${BTFCUT_DATA_DIR}" BTFCUT_DATA_DIR_FROM_BIN="${BTFCUT_DATA_DIR_FROM_BIN}"
          BTFCUT_MODULE_DIR_FROM_BIN="${BTFCUT_MODULE_DIR_FROM_BIN}"
          BTFCUT_BUILD_MODULE_DIR="${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/btfcut")
# opencl/source_loader.cpp needs btf::embedded::OpenclSources() from one of the two kernel sets,
# chosen by the binary being linked (the head target): the Evaluator sets BTFCUT_EVALUATOR_KERNELS.
# Listed as common's dependency so the linker sees the set after common's archive.
target_link_libraries(btfcut_common
  PUBLIC fmt::fmt OpenCL::OpenCL pugixml::pugixml nlohmann_json::nlohmann_json CLI11::CLI11
         ZLIB::ZLIB Threads::Threads glm::glm ${CMAKE_DL_LIBS}
         $<IF:$<BOOL:$<TARGET_PROPERTY:BTFCUT_EVALUATOR_KERNELS>>,btfcut_evaluator_kernels,btfcut_kernels>
  PRIVATE Imath::Imath PkgConfig::ISAL btfcut_warnings)
btfcut_add_revision(TARGET btfcut_common)  # btf::Version(), btf::GitRevision() (btfcut/version.h)

add_library(btfcut_decode STATIC ${decode_sources})
add_library(btfcut::decode ALIAS btfcut_decode)
target_link_libraries(btfcut_decode PUBLIC btfcut_common PRIVATE btfcut_warnings)

add_library(btfcut_encode STATIC ${encode_sources})
add_library(btfcut::encode ALIAS btfcut_encode)
target_link_libraries(btfcut_encode PUBLIC btfcut_decode Eigen3::Eigen PRIVATE btfcut_warnings)

add_library(btfcut_formats STATIC ${formats_sources})
add_library(btfcut::formats ALIAS btfcut_formats)
target_link_libraries(btfcut_formats PUBLIC btfcut_encode PRIVATE Imath::Imath btfcut_warnings)

# The embedded OpenCL sources: btf::embedded::OpenclSources(), which opencl/source_loader.cpp
# reads. Exactly one of the two sets goes into a binary (see btfcut_common's link).
add_library(btfcut_kernels STATIC)
add_library(btfcut::kernels ALIAS btfcut_kernels)
target_include_directories(btfcut_kernels PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
btfcut_embed_directory(TARGET btfcut_kernels NAME OpenclSources DIR ${BTFCUT_DATA_DIR}/OpenCL GLOB *.cl *.h)
add_library(btfcut_evaluator_kernels STATIC)
add_library(btfcut::evaluator_kernels ALIAS btfcut_evaluator_kernels)
target_include_directories(btfcut_evaluator_kernels PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# common/ by name: common/mlvq_ssim.h is the compressor's (shared with its C++ reference only).
btfcut_embed_directory(TARGET btfcut_evaluator_kernels NAME OpenclSources DIR ${BTFCUT_DATA_DIR}/OpenCL
                       GLOB evaluator/*.cl evaluator/*.h common/onion_slices.h common/color_transforms.h
                            common/azimuth_symmetry.h)

file(GLOB_RECURSE imageio_sources CONFIGURE_DEPENDS ${src}/image/*.cpp)
add_library(btfcut_imageio STATIC ${imageio_sources})
add_library(btfcut::imageio ALIAS btfcut_imageio)
target_link_libraries(btfcut_imageio PUBLIC btfcut_common PkgConfig::OpenImageIO PRIVATE btfcut_warnings)

# libbtfcut_images.so (btfcut/io/image_module.h): image::Write for the tools that load OpenImageIO
# only when they write an image. In lib/btfcut of the build tree and of the install prefix, so
# <exe dir>/../lib/btfcut finds it from build/bin, build/tests and an installed bin/ alike.
add_library(btfcut_images MODULE ${CMAKE_CURRENT_SOURCE_DIR}/image_module/image_module.cpp)
target_link_libraries(btfcut_images PRIVATE btfcut_imageio btfcut_warnings)
set_target_properties(btfcut_images PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/btfcut
                                               CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
install(TARGETS btfcut_images LIBRARY DESTINATION ${BTFCUT_INSTALL_LIBDIR}/btfcut COMPONENT tools)

add_library(btfcut_tools INTERFACE)
add_library(btfcut::tools ALIAS btfcut_tools)
target_link_libraries(btfcut_tools INTERFACE btfcut_formats btfcut_encode btfcut_decode btfcut_common)
