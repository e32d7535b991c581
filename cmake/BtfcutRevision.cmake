# btfcut_add_revision(TARGET <lib>): compiles the version and the git revision of the source tree
# into TARGET (btf::Version(), btf::GitRevision(), library/btfcut/version.h). The revision is read
# at every build, not at configure time, so a binary never reports a commit it was not built from;
# the generated file is rewritten only when the revision changes, so an unchanged tree relinks nothing.
set(BTFCUT_REVISION_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/BtfcutRevisionScript.cmake)

function(btfcut_add_revision)
  cmake_parse_arguments(ARG "" "TARGET" "" ${ARGN})
  find_package(Git QUIET)  # no git (a source tarball): the revision is "unknown"
  set(out ${CMAKE_CURRENT_BINARY_DIR}/version_info.cpp)
  add_custom_target(${ARG_TARGET}_revision
    COMMAND ${CMAKE_COMMAND} -DGIT=${GIT_EXECUTABLE} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
            -DVERSION=${PROJECT_VERSION} -DOUT=${out} -P ${BTFCUT_REVISION_SCRIPT}
    BYPRODUCTS ${out}
    COMMENT "Reading the git revision of ${CMAKE_SOURCE_DIR}"
    VERBATIM)
  target_sources(${ARG_TARGET} PRIVATE ${out})
  add_dependencies(${ARG_TARGET} ${ARG_TARGET}_revision)
endfunction()
