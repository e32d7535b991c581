# Installs the evaluator components of BUILD_DIR (the library, then the headers and CMake config,
# as the two Debian packages do) into BUILD_DIR/test-install, then configures, builds and runs
# examples/ as an outside project that only knows find_package(btfcut).
set(prefix ${BUILD_DIR}/test-install)
set(exampleBuild ${BUILD_DIR}/test-example-build)
file(REMOVE_RECURSE ${prefix} ${exampleBuild})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  message(STATUS "${out}")
endfunction()
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --component evaluator --prefix ${prefix})
if(EXISTS ${prefix}/include/btfcut/evaluator.h OR EXISTS ${prefix}/lib/cmake/btfcut)
  message(FATAL_ERROR "the run-time component contains development files")
endif()
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --component evaluator_dev --prefix ${prefix})
if(EXISTS ${prefix}/include/btfcut/code_btf.h OR EXISTS ${prefix}/lib/libbtfcut_compressor.a OR EXISTS ${prefix}/bin)
  message(FATAL_ERROR "the install contains more than the Evaluator")
endif()
# SANITIZE_FLAGS (a Sanitize tree): the outside project uses the same compiler and sanitizers; its
# programs carry none of our sanitizer hooks, so they run with the tree's ASAN_OPTIONS and
# UBSAN_OPTIONS, leak checking (PoCL's and LLVM's caches) off.
set(sanitize)
if(SANITIZE_FLAGS)
  set(sanitize -DCMAKE_C_COMPILER=${CC} -DCMAKE_CXX_COMPILER=${CXX} "-DCMAKE_C_FLAGS=${SANITIZE_FLAGS}"
               "-DCMAKE_CXX_FLAGS=${SANITIZE_FLAGS}")
  if(CXX MATCHES "clang")
    # The C example too needs UBSan's C++ part (vptr checks in our library), which clang links
    # into C++ programs only, and the libstdc++ that part is written against.
    list(APPEND sanitize "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize-link-c++-runtime -lstdc++")
  endif()
  set(ENV{ASAN_OPTIONS} "${ASAN_OPTIONS}")
  set(ENV{UBSAN_OPTIONS} "${UBSAN_OPTIONS}")
endif()
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples -B ${exampleBuild} -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release ${sanitize})
run(${CMAKE_COMMAND} --build ${exampleBuild})
run(${exampleBuild}/shade_plane ${GOLDEN})
run(${exampleBuild}/shade_plane_c ${GOLDEN})
