# tests/components: one folder per component.
btfcut_add_subdirectories()
