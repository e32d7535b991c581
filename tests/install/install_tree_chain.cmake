# Installs BUILD_DIR into BUILD_DIR/test-install-tree (all components), checks the layout, then runs
# the installed tools as a user would, with BTFCUT_DATA_DIR unset while the source tree still
# exists: the data must come from the install tree (share/btfcut next to bin/), not the checkout.
set(prefix ${BUILD_DIR}/test-install-tree)
set(work ${BUILD_DIR}/test-tmp/install_tree_chain)
file(REMOVE_RECURSE ${prefix} ${work})
file(MAKE_DIRECTORY ${work})
set(data ${prefix}/${DATA_DIR})
set(bin ${prefix}/${BIN_DIR})

# run(<what> COMMAND ...): fails the test with the command's output; leaves stdout in `out`, stderr
# in `err`.
function(run what)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=BTFCUT_DATA_DIR BTFCUT_TEMP_DIR=${work}/temp
                          POCL_CACHE_DIR=${BUILD_DIR}/pocl-cache ${ARGN}
                  WORKING_DIRECTORY ${work} RESULT_VARIABLE rc OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}): ${ARGN}\n${stdout}\n${stderr}")
  endif()
  set(out "${stdout}" PARENT_SCOPE)
  set(err "${stderr}" PARENT_SCOPE)
endfunction()
function(expect_exists path)
  if(NOT EXISTS ${path})
    message(FATAL_ERROR "not installed: ${path}")
  endif()
endfunction()

run("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(tool IN LISTS TOOLS)
  expect_exists(${bin}/${tool})
endforeach()
foreach(f configs/compress.xml configs/pipelines/hfm10.xml configs/stages/default.xml
          configs/preprocess_ubo2003.xml configs/resample.xml materials/default.xml scenes shaders)
  expect_exists(${data}/${f})
endforeach()
if(EXISTS ${data}/OpenCL)
  message(FATAL_ERROR "${data}/OpenCL is installed, but the kernels are compiled into the tools")
endif()
file(GLOB evaluator ${prefix}/${LIB_DIR}/libbtfcut_evaluator.so.*)
if(NOT evaluator)
  message(FATAL_ERROR "no ${prefix}/${LIB_DIR}/libbtfcut_evaluator.so.*")
endif()
expect_exists(${prefix}/${INCLUDE_DIR}/btfcut/evaluator.h)
expect_exists(${prefix}/${CMAKE_DIR}/btfcutConfig.cmake)

# The previewer links the Evaluator: the installed one must load the installed library ($ORIGIN RPATH).
run("ldd previewer" ldd ${bin}/previewer)
string(REGEX MATCH "libbtfcut_evaluator[^\n]*=> ([^ ]+)" found "${out}")
if(NOT CMAKE_MATCH_1 MATCHES "^${prefix}/")
  message(FATAL_ERROR "installed previewer loads the Evaluator from '${CMAKE_MATCH_1}', not ${prefix}:\n${out}")
endif()

# BTFCUT_DATA_DIR as an installed tool resolves it: its share/btfcut, or the environment's value.
file(WRITE ${work}/probe.xml "<BTFCut version=\"1.0\"><Material name=\"BTFCUT_DATA_DIR\"/></BTFCut>\n")
run("print-config" ${bin}/synthesizer ${work}/probe.xml unused --print-config --no-log-file)
file(REAL_PATH ${data} dataReal)
if(NOT out MATCHES "name=\"${data}\"" AND NOT out MATCHES "name=\"${dataReal}\"")
  message(FATAL_ERROR "an installed tool's BTFCUT_DATA_DIR is not ${data}:\n${out}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env BTFCUT_DATA_DIR=/elsewhere/data
                        ${bin}/synthesizer ${work}/probe.xml unused --print-config --no-log-file
                OUTPUT_VARIABLE out RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR NOT out MATCHES "name=\"/elsewhere/data\"")
  message(FATAL_ERROR "BTFCUT_DATA_DIR no longer overrides the installed data (${rc}):\n${out}")
endif()

# The chain, every config from the install tree; the compressor's reached through the marker.
file(READ ${data}/materials/default.xml material)
string(REGEX REPLACE "width=\"[0-9]+\" height=\"[0-9]+\"" "width=\"4\" height=\"4\"" material "${material}")
if(NOT material MATCHES "width=\"4\" height=\"4\"")
  message(FATAL_ERROR "could not make a 4x4 default material")
endif()
file(WRITE ${work}/default_4x4.xml "${material}")
file(WRITE ${work}/compress.xml "<BTFCut version=\"1.0\" src=\"BTFCUT_DATA_DIR/configs/compress.xml\"/>\n")
set(common --no-progress --no-log-file)
run("synthesizer" ${bin}/synthesizer default_4x4.xml raw ${common})
run("preprocessor" ${bin}/preprocessor ${data}/configs/preprocess_ubo2003.xml raw default.tempBTF ${common})
run("resampler" ${bin}/resampler ${data}/configs/resample.xml default.tempBTF default.onionBTF ${common})
run("compressor" ${bin}/compressor compress.xml default.onionBTF default.codeBTF ${common})
# Comparison images load the image module from the prefix's lib/btfcut (not the build tree's).
file(READ ${data}/configs/compress.xml images)
string(REPLACE "src=\"" "src=\"${data}/configs/" images "${images}")
string(REPLACE "</Compressor>" "<ComparisonImages directory=\"${work}/images\" texels=\"0\"/></Compressor>" images
       "${images}")
file(WRITE ${work}/images.xml "${images}")
run("compressor, comparison images" ${bin}/compressor images.xml default.onionBTF images.codeBTF ${common}
    --log-level debug)
string(REGEX MATCH "image module: [^\n]*" module "${out}${err}")
if(NOT module STREQUAL "image module: ${prefix}/lib/btfcut/libbtfcut_images.so" OR NOT EXISTS
   ${work}/images/raw_texel0_original.png)
  message(FATAL_ERROR "the installed compressor did not write its images through ${prefix}/lib/btfcut:\n${out}${err}")
endif()
run("btfinfo" ${bin}/btfinfo default.codeBTF --verify ${common})
if(NOT out MATCHES "4 x 4|4x4")
  message(FATAL_ERROR "btfinfo does not show a 4x4 codeBTF:\n${out}")
endif()
message(STATUS "${out}")
file(REMOVE_RECURSE ${work})
