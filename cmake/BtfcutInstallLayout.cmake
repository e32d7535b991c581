# Where `cmake --install` and the Debian packages put things, relative to the prefix. The tools find
# their data through BTFCUT_DATA_DIR_FROM_BIN (compiled into btfcut::common), derived here from the
# same two folders the install rules use, so the lookup cannot drift from the layout.
set(BTFCUT_INSTALL_BINDIR bin)
set(BTFCUT_INSTALL_LIBDIR lib)
set(BTFCUT_INSTALL_INCLUDEDIR include)
set(BTFCUT_INSTALL_DATADIR share/btfcut)
set(BTFCUT_INSTALL_CMAKEDIR ${BTFCUT_INSTALL_LIBDIR}/cmake/btfcut)
file(RELATIVE_PATH BTFCUT_DATA_DIR_FROM_BIN /prefix/${BTFCUT_INSTALL_BINDIR} /prefix/${BTFCUT_INSTALL_DATADIR})
file(RELATIVE_PATH BTFCUT_LIB_DIR_FROM_BIN /prefix/${BTFCUT_INSTALL_BINDIR} /prefix/${BTFCUT_INSTALL_LIBDIR})
# Modules loaded at run time (libbtfcut_images.so): lib/btfcut, the same relative to bin/ as
# build/lib/btfcut is to build/bin.
file(RELATIVE_PATH BTFCUT_MODULE_DIR_FROM_BIN /prefix/${BTFCUT_INSTALL_BINDIR} /prefix/${BTFCUT_INSTALL_LIBDIR}/btfcut)
