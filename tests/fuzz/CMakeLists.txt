# tests/fuzz: one libFuzzer harness per reader (docs/reliability.md). With BTFCUT_FUZZING they link
# libFuzzer (scripts/fuzz.sh runs them); in every other build they link replay_main.cpp and ctest
# replays the committed corpora (corpus/<target>/, regression inputs included) once each.
set(fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR})
find_package(glm REQUIRED)  # the raster and mesh readers are compiled in directly

function(btfcut_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;INCLUDES" ${ARGN})
  set(target fuzz_${name})
  add_executable(${target} fuzz_${name}.cpp ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE ${ARG_LIBS})
  target_include_directories(${target} PRIVATE ${fuzz_dir} ${ARG_INCLUDES})
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  if(BTFCUT_FUZZING)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(${target} PRIVATE replay_main.cpp)
    add_test(NAME fuzz_replay.${name} COMMAND ${target} ${fuzz_dir}/corpus/${name})
  endif()
endfunction()

btfcut_fuzz_target(temp_btf LIBS btfcut::tools)
btfcut_fuzz_target(onion_btf LIBS btfcut::tools)
btfcut_fuzz_target(state_btf LIBS btfcut::tools)
btfcut_fuzz_target(pca_btf LIBS btfcut::tools)
btfcut_fuzz_target(config LIBS btfcut::tools)
btfcut_fuzz_target(code_btf LIBS btfcut::Evaluator)
# The readers alone, not their libraries: the Previewer and the OpenGL rasterizer bring renderers
# and a GL context that the harnesses never touch.
btfcut_fuzz_target(btfraster SOURCES ${CMAKE_SOURCE_DIR}/utils/Previewer/preview/raster_file.cpp
                   INCLUDES ${CMAKE_SOURCE_DIR}/utils/Previewer LIBS btfcut::tools glm::glm)
btfcut_fuzz_target(obj SOURCES ${CMAKE_SOURCE_DIR}/components/RasterizerOpenGL/rasterizer_gl/mesh.cpp
                   INCLUDES ${CMAKE_SOURCE_DIR}/components/RasterizerOpenGL LIBS btfcut::tools glm::glm)
btfcut_fuzz_target(raw_names LIBS btfcut::preprocessor)
btfcut_fuzz_target(bonn_dfmf LIBS btfcut::preprocessor)
btfcut_fuzz_target(bonn_fmf LIBS btfcut::preprocessor)
btfcut_fuzz_target(bonn_pvf LIBS btfcut::preprocessor)
btfcut_fuzz_target(bonn_bdi LIBS btfcut::preprocessor)

# Writes the seed corpora from the tests' own fixtures and golden files (run by scripts/fuzz.sh
# --seeds; the output is committed).
if(NOT BTFCUT_FUZZING)
  add_executable(fuzz_make_seeds make_seeds.cpp ${CMAKE_SOURCE_DIR}/utils/Previewer/preview/raster_file.cpp)
  target_link_libraries(fuzz_make_seeds PRIVATE btfcut::tools glm::glm)
  target_include_directories(fuzz_make_seeds PRIVATE ${CMAKE_SOURCE_DIR}/tests ${CMAKE_SOURCE_DIR}/utils/Previewer)
  set_target_properties(fuzz_make_seeds PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endif()
