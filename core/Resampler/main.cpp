// The `resampler` executable: tempBTF -> onionBTF (Onion-Slices resampling, thesis 6.2.2).
// Everything lives in btfcut::resampler so that tests and benchmarks drive it without a process.
#include "resample/resampler.h"

int main(int argc, char** argv) { return btf::resample::Main(argc, argv); }
