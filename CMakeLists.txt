# btfcut: MLVQ compression and random-access decoding of measured BTFs (C++20 + OpenCL).
# Target-based build; executables land in build/bin, libraries in build/lib.
cmake_minimum_required(VERSION 3.25)
project(btfcut VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type (Debug, Release, RelWithDebInfo, Sanitize)" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(BTFCUT_BUILD_TESTS "Build the test suite" ON)
option(BTFCUT_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(BTFCUT_BUILD_EXAMPLES "Build examples/ in this tree (they also build alone, via find_package)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(BtfcutCompilerCache)
include(BtfcutWarnings)
include(BtfcutSanitize)
include(BtfcutFuzzing)
include(BtfcutEmbed)
include(BtfcutSubdirs)
include(BtfcutInstallLayout)
include(BtfcutRevision)

find_package(OpenCL REQUIRED)
find_package(pugixml REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Imath REQUIRED)
# Debian 12's OpenImageIOConfig.cmake lists /usr/include/opencv4 (absent without OpenCV) among its
# include directories, which makes CMake reject the target; its pkg-config file is correct.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OpenImageIO REQUIRED IMPORTED_TARGET OpenImageIO)
pkg_check_modules(ISAL REQUIRED IMPORTED_TARGET libisal)  # CRC-32 (library/btfcut/io/checksum.cpp)
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)  # header-only; the SVD of the PCA baseline and of library/btfcut/factor

# Where the tools find data/ (configs, OpenCL sources) when run from the build tree.
set(BTFCUT_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

add_subdirectory(library)
add_subdirectory(components)
add_subdirectory(core)
add_subdirectory(utils)

# Install and export: the renderer-facing Evaluator (components/Evaluator installs its target),
# the tools and their data (cmake/BtfcutInstall.cmake), the Debian packages (cmake/BtfcutPackaging.cmake).
include(CMakePackageConfigHelpers)
install(EXPORT btfcutTargets NAMESPACE btfcut:: DESTINATION ${BTFCUT_INSTALL_CMAKEDIR} COMPONENT evaluator_dev)
configure_package_config_file(cmake/btfcutConfig.cmake.in ${CMAKE_BINARY_DIR}/btfcutConfig.cmake
                              INSTALL_DESTINATION ${BTFCUT_INSTALL_CMAKEDIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/btfcutConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/btfcutConfig.cmake ${CMAKE_BINARY_DIR}/btfcutConfigVersion.cmake
        DESTINATION ${BTFCUT_INSTALL_CMAKEDIR} COMPONENT evaluator_dev)
include(BtfcutInstall)
include(BtfcutPackaging)
if(BTFCUT_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

if(BTFCUT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# A Sanitize tree: the sanitizer runtimes' defaults in every executable (cmake/BtfcutSanitize.cmake).
btfcut_link_sanitizer_defaults(${CMAKE_SOURCE_DIR})
