# components/Evaluator: the decode library a renderer links (thesis 6.1.3, 6.4). A shared library
# whose public interface is two headers with standard types only; btfcut::common + btfcut::decode (the codeBTF reader, codebook unpacking, OpenCL host code,
# logging) is linked in privately and hidden, so an installed copy needs no other btfcut package.
# It never includes or links compressor code.
file(GLOB evaluator_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(btfcut_evaluator SHARED ${evaluator_sources})
add_library(btfcut::Evaluator ALIAS btfcut_evaluator)
target_include_directories(btfcut_evaluator
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(btfcut_evaluator PRIVATE btfcut::decode btfcut::common btfcut_warnings)
# The batched coordinates' loops vectorise only when a select may evaluate both arms (a division,
# sqrt without errno): these change no value, only what a trap or errno would report.
set_source_files_properties(src/query_coords.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
set_target_properties(btfcut_evaluator PROPERTIES BTFCUT_EVALUATOR_KERNELS ON)  # its own kernels only
set_target_properties(btfcut_evaluator PROPERTIES
  OUTPUT_NAME btfcut_evaluator
  EXPORT_NAME Evaluator
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  PUBLIC_HEADER "include/btfcut/evaluator.h;include/btfcut/evaluator_c.h")
# The static common library is compiled with default visibility: keep its symbols out of ours.
target_link_options(btfcut_evaluator PRIVATE "LINKER:--exclude-libs,ALL")
# A renderer links the C API from C as well as C++: nothing beyond the standard library.
target_compile_features(btfcut_evaluator INTERFACE cxx_std_20)

# Two install components, as Debian splits a library: "evaluator" is the versioned shared library
# a renderer needs at run time (libbtfcut-evaluator0), "evaluator_dev" the headers, the unversioned
# .so link and the CMake config to build against it (libbtfcut-evaluator-dev).
install(TARGETS btfcut_evaluator EXPORT btfcutTargets
  LIBRARY DESTINATION ${BTFCUT_INSTALL_LIBDIR} COMPONENT evaluator NAMELINK_COMPONENT evaluator_dev
  PUBLIC_HEADER DESTINATION ${BTFCUT_INSTALL_INCLUDEDIR}/btfcut COMPONENT evaluator_dev)

if(BTFCUT_BUILD_BENCHMARKS)
  add_executable(bench_evaluator bench/bench_evaluator.cpp)
  target_link_libraries(bench_evaluator PRIVATE btfcut::Evaluator btfcut::tools btfcut_warnings)
  # The factor stage's decoder against this library's C++ path on the same material (issue 11).
  add_executable(bench_factor_decode bench/bench_factor_decode.cpp)
  target_link_libraries(bench_factor_decode PRIVATE btfcut::Evaluator btfcut::tools btfcut_warnings)
  # The machine's memory latency, parallelism and bandwidth: the limit the decode rates are read
  # against (docs/evaluator.md, "The limit").
  find_package(benchmark REQUIRED)  # libbenchmark-dev
  add_executable(bench_memory_limits bench/bench_memory_limits.cpp)
  target_link_libraries(bench_memory_limits PRIVATE benchmark::benchmark btfcut_warnings)
endif()
