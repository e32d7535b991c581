// The pca_baseline command line: subcommands compress, decode, quality and bench over the
// library (CLI11 through btf::cli::Tool: --help, --log-level, --report, --platform/--device).
#pragma once

namespace btf::pca {

int Main(int argc, char** argv);

}  // namespace btf::pca
