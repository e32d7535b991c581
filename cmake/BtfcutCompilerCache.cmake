# Compiles through ccache when it is installed (BTFCUT_CCACHE=OFF turns it off). Why: a full build
# takes 7-10 minutes on the 2-core development machine, and every git worktree or extra build tree
# (packages, fuzzing, a second branch) used to pay it again. CCACHE_BASEDIR = the source tree makes
# the cached paths relative, so two checkouts of the same commit share their objects.
option(BTFCUT_CCACHE "Compile through ccache when it is found" ON)
if(BTFCUT_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(BTFCUT_CCACHE_PROGRAM ccache)
  if(BTFCUT_CCACHE_PROGRAM)
    set(launcher ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${CMAKE_SOURCE_DIR} ${BTFCUT_CCACHE_PROGRAM})
    set(CMAKE_C_COMPILER_LAUNCHER ${launcher})
    set(CMAKE_CXX_COMPILER_LAUNCHER ${launcher})
    message(STATUS "btfcut: compiling through ${BTFCUT_CCACHE_PROGRAM}")
    # With debug info (-g: the Sanitize and fuzzing trees) ccache also hashes the build folder,
    # which CCACHE_BASEDIR does not cover, so a second checkout's tree missed every object (a CI
    # clone rebuilt its Sanitize tree for 17 minutes with a full cache). Mapping the source tree
    # in the debug info makes ccache hash the mapped folder instead; reports then name sources
    # relative to the build folder (../library/...). Not in Release or a developer's Debug tree.
    if(CMAKE_BUILD_TYPE STREQUAL "Sanitize" OR BTFCUT_FUZZING)
      add_compile_options(-fdebug-prefix-map=${CMAKE_SOURCE_DIR}=.)
    endif()
  endif()
endif()
