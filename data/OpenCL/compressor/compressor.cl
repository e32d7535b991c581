// Every kernel of the Compressor in one program, so that PoCL compiles once per run (kernels
// compile lazily and slowly on the CPU device).
#include "ssim_compare.cl"
#include "gather_scale.cl"
#include "color_transform.cl"
