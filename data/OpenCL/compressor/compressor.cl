// Every kernel of the Compressor in one program, so that PoCL compiles once per run (kernels
// compile lazily and slowly on the CPU device).
#include "color_transform.cl"
#include "gather_scale.cl"
#include "ssim_compare.cl"
