# Debian packages by CPack, one per install component (scripts/package.sh runs it):
#   btfcut                   "tools": the executables and share/btfcut
#   libbtfcut-evaluator0     "evaluator": the shared decode library alone
#   libbtfcut-evaluator-dev  "evaluator_dev": headers, the .so link, the CMake package config
# Run-time dependencies on Debian's libraries come from dpkg-shlibdeps reading the binaries; only
# what it cannot see is listed here: our own packages and the OpenCL driver (an ICD the loader
# opens at run time, so no binary names it).
set(BTFCUT_PACKAGE_CONTACT "btfcut developers <btfcut@example.invalid>"
    CACHE STRING "Maintainer field of the Debian packages")

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME btfcut)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT ${BTFCUT_PACKAGE_CONTACT})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "MLVQ compression and random-access decoding of measured BTFs")
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL tools evaluator evaluator_dev)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # NAME_VERSION-RELEASE_ARCH.deb
set(CPACK_DEBIAN_PACKAGE_RELEASE 1)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_ENABLE_COMPONENT_DEPENDS ON)  # CPACK_COMPONENT_*_DEPENDS become "(= version)"
# dpkg-shlibdeps resolves the tools' $ORIGIN RPATH to the final /usr/lib, where our library is not
# yet installed: let it find the build tree's copy (the dependency on it is the component one above).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS ${CMAKE_LIBRARY_OUTPUT_DIRECTORY})

set(CPACK_DEBIAN_TOOLS_PACKAGE_NAME btfcut)
set(CPACK_DEBIAN_TOOLS_PACKAGE_SECTION graphics)
set(CPACK_COMPONENT_TOOLS_DEPENDS evaluator)  # the previewers link the decode library
# The compressor and the resampler's OpenCL path need a device; PoCL is the one every machine has.
set(CPACK_DEBIAN_TOOLS_PACKAGE_DEPENDS "pocl-opencl-icd | opencl-icd")
set(CPACK_COMPONENT_TOOLS_DESCRIPTION
    "Command-line tools: synthesizer, preprocessor, resampler, compressor, previewers, btfinfo,
the PCA baseline, with their configs, pipelines, scenes and materials in /usr/share/btfcut.")

set(CPACK_DEBIAN_EVALUATOR_PACKAGE_NAME libbtfcut-evaluator0)
set(CPACK_DEBIAN_EVALUATOR_PACKAGE_SECTION libs)
# The Evaluator falls back to its C++ path without an OpenCL device, so the driver is a recommendation.
set(CPACK_DEBIAN_EVALUATOR_PACKAGE_RECOMMENDS "pocl-opencl-icd | opencl-icd")
# A shlibs file for the library package, so packages built against it depend on it (CPackDeb
# has no per-component switch; the other packages hold no shared library).
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS ON)
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS_POLICY ">=")
set(CPACK_COMPONENT_EVALUATOR_DESCRIPTION
    "The decode library a renderer links: evaluates codeBTF files at random access
(OpenCL, or its C++ path without a device).")

set(CPACK_DEBIAN_EVALUATOR_DEV_PACKAGE_NAME libbtfcut-evaluator-dev)
set(CPACK_DEBIAN_EVALUATOR_DEV_PACKAGE_SECTION libdevel)
set(CPACK_COMPONENT_EVALUATOR_DEV_DEPENDS evaluator)
set(CPACK_COMPONENT_EVALUATOR_DEV_DESCRIPTION
    "Headers (C and C++) and the CMake package config of the Evaluator:
find_package(btfcut) and target_link_libraries(app btfcut::Evaluator).")

include(CPack)
