// The Transform node's colour conversion (thesis 3.5, 6.3.5.7), one work-item per pixel.
// Reference: CpuBackend::Transform (the same common/color_transforms.h functions).
#include "common/color_transforms.h"

// Pixel p reads source[p * sourceStride + sourceFirst + {0,1,2}] and writes
// target[p * targetStride + targetFirst + {0,1,2}]. kind: BTF_TRANSFORM_*; inverse: 0 or 1.
__kernel void ColorTransform(__global const float* source, __global float* target, const uint count,
                             const uint sourceStride, const uint sourceFirst, const uint targetStride,
                             const uint targetFirst, const uint kind, const int inverse) {
  const size_t gid = get_global_id(0);
  if (gid >= count) return;
  __global const float* in = source + gid * sourceStride + sourceFirst;
  __global float* out = target + gid * targetStride + targetFirst;
  const BtfColor3 value = BtfApplyTransform(kind, inverse, BtfMakeColor3(in[0], in[1], in[2]));
  out[0] = value.c0;
  out[1] = value.c1;
  out[2] = value.c2;
}
