// A function built twice, for AVX2 and for any x86-64, chosen at load time (GNU ifunc). The build
// targets plain x86-64; the hot loops that gain from wider vectors carry this. AVX2 does not imply
// FMA in GCC, so both builds of a function perform the same roundings and give the same bits.
#pragma once

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define BTFCUT_AVX2_CLONES [[gnu::target_clones("avx2", "default")]]
#else
#define BTFCUT_AVX2_CLONES
#endif
