// Linked into every executable of a Sanitize tree (cmake/BtfcutSanitize.cmake). The sanitizer
// runtimes call these hooks for their defaults before they read ASAN_OPTIONS, UBSAN_OPTIONS and
// LSAN_OPTIONS, so a test, a tool that a script test starts and a developer's own run of a tool all
// behave the same without an environment to set (docs/reliability.md, "CI"). The option strings
// (BTFCUT_ASAN_OPTIONS, BTFCUT_UBSAN_OPTIONS) are defined once in cmake/BtfcutSanitize.cmake.
extern "C" {

// use_sigaltstack=0: LLVM, in PoCL's kernel compiler, replaces a thread's alternate signal stack by
// a heap block of its own (79,040 bytes); at that thread's exit ASan then fails its own CHECK
// ("unable to unmap") trying to unmap the stack it believes it made
// (ConcurrentLoad.EveryThreadGetsTheOpenCLDeviceAndTheSameValues builds programs on six threads:
// it fails with ASAN_OPTIONS=use_sigaltstack=1). The cost: a stack overflow crashes without
// ASan's report (still a failing test).
//
// intercept_tls_get_addr=0: clang 14's runtime (and every one before LLVM 17's fix b1bd52cd,
// google/sanitizers#1409) takes a dynamic TLS block whose start lies 16 bytes past a page boundary
// for a pre-2.25 glibc block with a header, and reads the two words before it as that block's
// address and size. Since glibc 2.25 there is no header; a malloc'd block sits there by chance, and
// LeakSanitizer's tracer then scans a made-up range at exit and dies ("Tracer caught signal 11",
// "LeakSanitizer has encountered a fatal error") after the program did its work: CI's study_quick
// failed so in bench_evaluator, which passed 12 reruns here. The cost: dynamic TLS blocks (those
// of dlopen'ed libraries: PoCL, LLVM) are not scanned as roots, so what only they point to could
// read as leaked; the leak suppressions below already cover what those libraries allocate.
const char* __asan_default_options() { return BTFCUT_ASAN_OPTIONS; }

// halt_on_error=1: a Sanitize build compiles with -fsanitize=undefined, which by default reports
// undefined behaviour and carries on; a report must fail the test that caused it.
const char* __ubsan_default_options() { return BTFCUT_UBSAN_OPTIONS; }

// What PoCL and the LLVM it compiles kernels with keep until exit (their caches, pass registries,
// the kernel compiler's module pools) is reported as leaked by every program that builds an OpenCL
// program; no frame of ours is on those stacks. A leak with no PoCL or LLVM frame is still reported.
const char* __lsan_default_suppressions() { return "leak:libpocl.so\nleak:libLLVM\n"; }
}
