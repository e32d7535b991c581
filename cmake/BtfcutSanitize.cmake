# The "Sanitize" build type: AddressSanitizer and UndefinedBehaviorSanitizer with debug info.
# clang builds such a tree in a third of gcc's time (docs/reliability.md), so CI uses clang.
set(CMAKE_CXX_FLAGS_SANITIZE "-O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined" CACHE STRING "" FORCE)
set(CMAKE_C_FLAGS_SANITIZE "-O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined" CACHE STRING "" FORCE)
set(CMAKE_EXE_LINKER_FLAGS_SANITIZE "-fsanitize=address,undefined" CACHE STRING "" FORCE)
set(CMAKE_SHARED_LINKER_FLAGS_SANITIZE "-fsanitize=address,undefined" CACHE STRING "" FORCE)

if(CMAKE_BUILD_TYPE STREQUAL "Sanitize")
  # The runtimes' defaults (options, leak suppressions) as hooks in every executable.
  # The options, once: compiled into the hooks, and set in the environment of the processes that
  # are not ours (Python, the outside-project example; with leak checking off there). Why each:
  # cmake/sanitize/sanitizer_defaults.cpp.
  set(BTFCUT_ASAN_OPTIONS "use_sigaltstack=0:intercept_tls_get_addr=0")
  set(BTFCUT_UBSAN_OPTIONS "halt_on_error=1:print_stacktrace=1")
  add_library(btfcut_sanitizer_defaults OBJECT ${CMAKE_CURRENT_LIST_DIR}/sanitize/sanitizer_defaults.cpp)
  target_compile_definitions(btfcut_sanitizer_defaults PRIVATE BTFCUT_ASAN_OPTIONS="${BTFCUT_ASAN_OPTIONS}"
                                                               BTFCUT_UBSAN_OPTIONS="${BTFCUT_UBSAN_OPTIONS}")

  # The shared runtime a process that is not ours (Python, for the package and the Mitsuba plugin)
  # must preload to load our sanitized shared library: clang links its runtime statically into
  # executables only, so the library's __asan_*/__ubsan_* references find nothing in python3.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    set(runtime_names libclang_rt.asan-x86_64.so)
  else()
    set(runtime_names libasan.so libubsan.so)
  endif()
  set(BTFCUT_SANITIZER_PRELOAD)
  foreach(name IN LISTS runtime_names)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=${name} OUTPUT_VARIABLE path
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND BTFCUT_SANITIZER_PRELOAD ${path})
  endforeach()
  string(REPLACE ";" ":" BTFCUT_SANITIZER_PRELOAD "${BTFCUT_SANITIZER_PRELOAD}")
endif()

# Called once at the end of the top-level CMakeLists: links the hooks into every executable
# target of `dir` and the directories below it.
function(btfcut_link_sanitizer_defaults dir)
  if(NOT TARGET btfcut_sanitizer_defaults)
    return()
  endif()
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target IN LISTS targets)
    get_target_property(type ${target} TYPE)
    if(type STREQUAL "EXECUTABLE")
      target_link_libraries(${target} PRIVATE btfcut_sanitizer_defaults)
    endif()
  endforeach()
  get_property(subdirectories DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(subdirectory IN LISTS subdirectories)
    btfcut_link_sanitizer_defaults(${subdirectory})
  endforeach()
endfunction()
