// Short vectors for the search's hot loops (GCC/Clang vector extensions): SSE2 pairs in a plain
// x86-64 build, whole AVX registers in the functions built with BTFCUT_AVX2_CLONES as well. The loops
// that use them fix the order of every operation and use no fused multiply-add (AVX2 here does
// not imply FMA), so both builds of a function give the same bits: the codeBTF does not depend
// on the machine that compressed it.
#pragma once

#include "btfcut/util/target_clones.h"

#include <cstring>

// Values of these types cross no ABI boundary (inline helpers, locals of the files that include
// this): the note that an AVX vector returned without AVX changes the ABI does not apply there.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace btf::compress {

using Double4 = double __attribute__((vector_size(32)));
using Float4 = float __attribute__((vector_size(16)));
using Float8 = float __attribute__((vector_size(32)));

inline Double4 LoadDouble4(const float* from) {
  Float4 f;
  std::memcpy(&f, from, sizeof f);
  return __builtin_convertvector(f, Double4);
}

inline Float8 LoadFloat8(const float* from) {
  Float8 f;
  std::memcpy(&f, from, sizeof f);
  return f;
}

inline void StoreFloat8(const Float8& f, float* to) { std::memcpy(to, &f, sizeof f); }

}  // namespace btf::compress
