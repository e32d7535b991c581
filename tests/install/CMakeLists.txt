# tests/install: what `cmake --install` and the Debian packages deliver, without a network.
#   install_tree_chain  installs everything into build/test-install-tree and runs the whole chain
#                       from there on the default material at 4x4 texels, data found next to bin/
#   debian_packages     builds the three .deb files with CPack and checks their contents and the
#                       dependencies dpkg-shlibdeps computed
# scripts/test-packages.sh goes further: it installs the packages into a fresh Debian root.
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
  set_tests_properties(debian_packages PROPERTIES TIMEOUT 900)
else()
  message(WARNING "dpkg-deb or dpkg-shlibdeps missing (scripts/install-deps.sh installs dpkg-dev): test debian_packages not added")
endif()
