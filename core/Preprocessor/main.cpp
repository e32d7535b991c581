// The `preprocessor` executable: raw BTF image folders -> one tempBTF file.
// Everything lives in btfcut::preprocessor so that the tests can drive it without a process.
#include "preprocess/preprocessor.h"

int main(int argc, char** argv) { return btf::preprocess::Main(argc, argv); }
