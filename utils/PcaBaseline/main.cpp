// pca_baseline compress|decode|quality|bench: the PCA/SVD baseline that MLVQ is compared with;
// a thin front end over btfcut::pca_baseline (docs/pca-baseline.md).
#include "pca/pca_commands.h"

int main(int argc, char** argv) { return btf::pca::Main(argc, argv); }
