# BTFCUT_FUZZING: the libFuzzer build (tests/fuzz, scripts/fuzz.sh). Clang only; every target is
# instrumented for coverage, ASan and UBSan, and FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION makes
# the readers compute checksums without enforcing them (io::ChecksumMismatch): never a product.
option(BTFCUT_FUZZING "libFuzzer build of tests/fuzz (clang; checksums not enforced, never ship it)" OFF)
if(BTFCUT_FUZZING)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "BTFCUT_FUZZING needs clang (CC=clang CXX=clang++), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  message(WARNING "BTFCUT_FUZZING: checksums are not enforced in this build; use it for fuzzing only")
  # Global on purpose: libFuzzer's coverage must see every library the harnesses reach.
  add_compile_definitions(FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION)
  add_compile_options(-g -O1 -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,address,undefined
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
