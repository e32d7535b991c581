// The `previewer_int` executable: the interactive BTF previewer (thesis 6.5.1). Everything lives in
// btfcut::previewer_int so that tests drive the same code.
#include "interactive/viewer.h"

int main(int argc, char** argv) { return btf::preview::InteractiveMain(argc, argv); }
