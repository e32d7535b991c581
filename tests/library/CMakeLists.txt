# tests/library/: every subfolder with a CMakeLists.txt is one component.
btfcut_add_subdirectories()
