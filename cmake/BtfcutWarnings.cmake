# Warning flags as an interface target, so that only our own targets get them (no global flags).
add_library(btfcut_warnings INTERFACE)
target_compile_options(btfcut_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
    -Wnon-virtual-dtor -Woverloaded-virtual -Wdouble-promotion -Wformat=2>)
