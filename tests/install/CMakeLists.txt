# tests/install: what `cmake --install` and the Debian packages deliver, without a network.
#   install_tree_chain  installs everything into build/test-install-tree and runs the whole chain
#                       from there on the default material at 4x4 texels, data found next to bin/
#   debian_packages     builds the three .deb files with CPack and checks their contents and the
#                       dependencies dpkg-shlibdeps computed
#   debian_packages_fresh_root  scripts/test-packages.sh on those .debs: a fresh Debian 12 root
#                       (debootstrap from the Debian mirror), apt-get install, the chain, examples/
#                       against the dev package; 4-6 minutes, mostly downloads (label "packages",
#                       `ctest -LE packages` leaves it out); only where it can run: as root, with debootstrap
add_test(NAME install_tree_chain
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} "-DTOOLS=${BTFCUT_TOOLS}"
          -DDATA_DIR=${BTFCUT_INSTALL_DATADIR} -DBIN_DIR=${BTFCUT_INSTALL_BINDIR}
          -DLIB_DIR=${BTFCUT_INSTALL_LIBDIR} -DINCLUDE_DIR=${BTFCUT_INSTALL_INCLUDEDIR}
          -DCMAKE_DIR=${BTFCUT_INSTALL_CMAKEDIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/install_tree_chain.cmake)
set_tests_properties(install_tree_chain PROPERTIES TIMEOUT 600)

find_program(BTFCUT_DPKG_DEB dpkg-deb)
find_program(BTFCUT_DPKG_SHLIBDEPS dpkg-shlibdeps)
if(BTFCUT_DPKG_DEB AND BTFCUT_DPKG_SHLIBDEPS)
  add_test(NAME debian_packages
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} "-DTOOLS=${BTFCUT_TOOLS}"
            -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/debian_packages.cmake)
  set_tests_properties(debian_packages PROPERTIES TIMEOUT 900 FIXTURES_SETUP btfcut_debs LABELS packages)
  find_program(BTFCUT_DEBOOTSTRAP debootstrap)
  execute_process(COMMAND id -u OUTPUT_VARIABLE uid OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(CMAKE_BUILD_TYPE STREQUAL "Sanitize")
    # What users install are Release packages; sanitized ones need the sanitizer runtime in the
    # fresh root and say nothing about the packages shipped (the package contents test above runs).
    message(STATUS "Sanitize tree: test debian_packages_fresh_root not added (a test of the Release packages)")
  elseif(BTFCUT_DEBOOTSTRAP AND uid STREQUAL "0")
    add_test(NAME debian_packages_fresh_root
      COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/test-packages.sh ${CMAKE_BINARY_DIR}/test-packages)
    set_tests_properties(debian_packages_fresh_root PROPERTIES TIMEOUT 1500 FIXTURES_REQUIRED btfcut_debs
                         LABELS packages)
  else()
    message(STATUS "not root or no debootstrap: test debian_packages_fresh_root not added (run scripts/test-packages.sh)")
  endif()
else()
  message(WARNING "dpkg-deb or dpkg-shlibdeps missing (scripts/install-deps.sh installs dpkg-dev): test debian_packages not added")
endif()
