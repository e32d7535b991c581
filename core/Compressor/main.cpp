// The `compressor` executable: onionBTF -> codeBTF by the XML-configured MLVQ pipeline.
// Everything lives in btfcut::compressor so that the tests can drive it without a process.
#include "compress/compressor.h"

int main(int argc, char** argv) { return btf::compress::Main(argc, argv); }
