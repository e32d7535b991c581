// The `previewer` executable: preview images of BTF data and image comparison (thesis 6.5.2).
// Everything lives in btfcut::previewer so that tests drive it without a process.
#include "preview/previewer.h"

int main(int argc, char** argv) { return btf::preview::Main(argc, argv); }
