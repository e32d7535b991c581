# Install rules of the tools and their data (the Evaluator installs itself, components/Evaluator).
# A tool is every executable defined directly in a core/ or utils/ component folder; benchmarks and
# helpers live in bench/ subfolders and stay in the build tree. Deriving the list from the tree
# means a new tool is installed (and its --version tested) without anyone remembering to list it.
# Components: "tools" = bin/ + share/btfcut (the btfcut package).
function(btfcut_collect_tools out)
  set(tools)
  foreach(area core utils)
    get_property(folders DIRECTORY ${CMAKE_SOURCE_DIR}/${area} PROPERTY SUBDIRECTORIES)
    foreach(folder IN LISTS folders)
      get_property(targets DIRECTORY ${folder} PROPERTY BUILDSYSTEM_TARGETS)
      foreach(target IN LISTS targets)
        get_target_property(type ${target} TYPE)
        if(type STREQUAL "EXECUTABLE")
          list(APPEND tools ${target})
        endif()
      endforeach()
    endforeach()
  endforeach()
  list(SORT tools)
  set(${out} ${tools} PARENT_SCOPE)
endfunction()

btfcut_collect_tools(BTFCUT_TOOLS)
message(STATUS "btfcut tools to install: ${BTFCUT_TOOLS}")
# Tools that link the Evaluator (previewer, previewer_int) find it next to them in any prefix.
set_target_properties(${BTFCUT_TOOLS} PROPERTIES INSTALL_RPATH "$ORIGIN/${BTFCUT_LIB_DIR_FROM_BIN}")
install(TARGETS ${BTFCUT_TOOLS} RUNTIME DESTINATION ${BTFCUT_INSTALL_BINDIR} COMPONENT tools)
# Everything the install rules need built, and nothing else: scripts/package.sh builds this, so a
# package needs neither the tests nor the benchmarks compiled.
add_custom_target(btfcut_installed)
add_dependencies(btfcut_installed ${BTFCUT_TOOLS} btfcut_evaluator)

# data/ as the tools read it at run time: configs (with pipelines/, stages/), scenes, materials.
# The GLSL shaders ship too (4 small files a user can copy and point $BTFCUT_SHADER_DIR at). The
# OpenCL sources do not: they are compiled into the binaries, and $BTFCUT_OPENCL_DIR (kernel
# development) belongs with a checkout whose host code matches them.
install(DIRECTORY ${BTFCUT_DATA_DIR}/ DESTINATION ${BTFCUT_INSTALL_DATADIR} COMPONENT tools
        PATTERN OpenCL EXCLUDE)

# The Mitsuba 3 plugin as users run it outside a checkout (docs/mitsuba.md): the Python package's
# sources, the example scene and its scripts, in the checkout's layout under share/btfcut/mitsuba,
# so that share/btfcut/mitsuba/scripts/mitsuba/render.sh sets up its venv from them.
install(DIRECTORY ${CMAKE_SOURCE_DIR}/python DESTINATION ${BTFCUT_INSTALL_DATADIR}/mitsuba COMPONENT tools
        PATTERN __pycache__ EXCLUDE PATTERN build EXCLUDE PATTERN *.egg-info EXCLUDE)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/examples/mitsuba DESTINATION ${BTFCUT_INSTALL_DATADIR}/mitsuba/examples
        COMPONENT tools PATTERN __pycache__ EXCLUDE)
install(PROGRAMS ${CMAKE_SOURCE_DIR}/scripts/mitsuba/render.sh ${CMAKE_SOURCE_DIR}/scripts/mitsuba/benchmark.sh
                 ${CMAKE_SOURCE_DIR}/scripts/mitsuba/setup-venv.sh
        DESTINATION ${BTFCUT_INSTALL_DATADIR}/mitsuba/scripts/mitsuba COMPONENT tools)
install(FILES ${CMAKE_SOURCE_DIR}/scripts/mitsuba/env.sh ${CMAKE_SOURCE_DIR}/scripts/mitsuba/requirements.txt
        DESTINATION ${BTFCUT_INSTALL_DATADIR}/mitsuba/scripts/mitsuba COMPONENT tools)
